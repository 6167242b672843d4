// A batch worker thread: generates blocks of loops (seeds prefix-i) and hands back their text, or,
// for svg-dir, writes their files itself. The main thread puts the blocks in seed order.

import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { parentPort, workerData } from "node:worker_threads";
import { batchRecord, generateLoop, svgFileName, svgOf } from "./formats.ts";
import type { BlockRequest, BlockResult, WorkerSetup } from "./pool.ts";

const setup = workerData as WorkerSetup;
const port = parentPort;
if (port === null) throw new Error("worker.ts runs as a worker thread");

function run({ block, start, end }: BlockRequest): BlockResult {
  let text = "";
  for (let i = start; i < end; i++) {
    const generated = generateLoop(setup.job, `${setup.prefix}-${setup.first + i}`);
    if (setup.format === "svg-dir") {
      writeFileSync(join(setup.dir, svgFileName(generated.seed)), svgOf(generated, setup.job.look));
    } else text += batchRecord(generated, setup.format, setup.job.look);
  }
  return { block, text, count: end - start };
}

port.on("message", (request: BlockRequest) => {
  try {
    port.postMessage(run(request));
  } catch (error) {
    port.postMessage({ block: request.block, error: error instanceof Error ? error.message : String(error) });
  }
});
