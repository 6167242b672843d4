// A batch worker thread: generates blocks of loops (seeds prefix-i) and hands back their text, or,
// for svg-dir, writes their files itself. The main thread puts the blocks in seed order.

import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { parentPort, workerData } from "node:worker_threads";
import { UsageError } from "./errors.ts";
import { batchRecord, generateLoop, svgFileName, svgOf } from "./formats.ts";
import type { BlockRequest, BlockResult, WorkerSetup } from "./pool.ts";
import { isFileFormat, isNoTrack, loopFiles } from "./trackFormats.ts";

const setup = workerData as WorkerSetup;
const port = parentPort;
if (port === null) throw new Error("worker.ts runs as a worker thread");

function run({ block, start, end }: BlockRequest): BlockResult {
  let text = "";
  const skipped: string[] = [];
  for (let i = start; i < end; i++) {
    const seed = setup.seeds?.[i] ?? `${setup.prefix}-${setup.first + i}`;
    let generated;
    try {
      generated = generateLoop(setup.job, seed);
    } catch (error) {
      if (setup.skipInvalid === true && error instanceof UsageError && isNoTrack(error.message)) {
        skipped.push(seed);
        continue;
      }
      throw error;
    }
    const stem = svgFileName(generated.seed).slice(0, -4);
    if (setup.format === "svg-dir") {
      writeFileSync(join(setup.dir, `${stem}.svg`), svgOf(generated, setup.job.look));
    } else if (isFileFormat(setup.format)) {
      for (const file of loopFiles(generated, setup.format, setup.flags ?? {}, stem))
        writeFileSync(join(setup.dir, `${stem}${file.suffix}`), file.data);
    } else text += batchRecord(generated, setup.format, setup.job.look);
  }
  return { block, text, count: end - start, skipped };
}

port.on("message", (request: BlockRequest) => {
  try {
    port.postMessage(run(request));
  } catch (error) {
    port.postMessage({
      block: request.block,
      error: error instanceof Error ? error.message : String(error),
      usage: error instanceof UsageError,
    });
  }
});
