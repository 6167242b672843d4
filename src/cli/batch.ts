// `quintic-loops batch`: N loops with seeds P-0 … P-(N−1) on K worker threads, written in seed
// order as they come (memory flat in N), to a temporary file or folder renamed when complete.

import { availableParallelism } from "node:os";
import { generate, LIMITS, seedProblem, toPlotSheet } from "../core/index.ts";
import { BATCH_OPTIONS, choice, readFlags, text, wholeNumber } from "./args.ts";
import { readContour } from "./contour.ts";
import { EXIT, quote, UsageError } from "./errors.ts";
import { BATCH_CSV_HEADER, BATCH_FORMATS, type Job } from "./formats.ts";
import { readLook } from "./generate.ts";
import { BATCH_HELP } from "./help.ts";
import { AtomicDir, AtomicFile } from "./output.ts";
import { runPool } from "./pool.ts";
import { Progress, summary } from "./progress.ts";

export const MAX_COUNT = 100_000_000;
export const MAX_JOBS = 256;

/** Loops a block: large enough that messages cost little, small enough to keep every worker busy. */
export function blockSize(count: number, jobs: number): number {
  return Math.max(1, Math.min(250, Math.ceil(count / (jobs * 16))));
}

/** A sink for stdout that behaves like an AtomicFile (it cannot be taken back). */
class StdoutSink {
  constructor(private readonly stream: NodeJS.WriteStream) {}
  /** A promise when the pipe is full: the pool waits for it to drain. */
  write(chunk: string): Promise<void> | undefined {
    if (this.stream.write(chunk)) return undefined;
    return new Promise((resolve) => this.stream.once("drain", () => resolve()));
  }
  commit(): void {}
  abandon(): void {}
}

export async function runBatch(args: readonly string[]): Promise<number> {
  const values = readFlags("batch", args, BATCH_OPTIONS);
  if (values.help === true) {
    process.stdout.write(BATCH_HELP);
    return EXIT.ok;
  }
  if (values.count === undefined)
    throw new UsageError(`batch: --count is required (a whole number from 1 to ${MAX_COUNT})`);
  const count = wholeNumber(values, "count", 1, MAX_COUNT, 1);
  const format = choice(values, "format", BATCH_FORMATS, "jsonl");
  const cores = availableParallelism();
  const jobs = wholeNumber(values, "jobs", 1, MAX_JOBS, cores);
  const prefix = text(values, "seed-prefix") ?? "loop";
  // --start K: seeds P-K … P-(K+N−1), so that a job array can split one batch into parts.
  const start = wholeNumber(values, "start", 0, MAX_COUNT, 0);
  const last = `-${start + count - 1}`;
  for (const seed of [`${prefix}-${start}`, `${prefix}-${start + count - 1}`]) {
    const problem = seedProblem(seed);
    if (problem === null) continue;
    const longest = LIMITS.maxSeedLength - [...last].length;
    throw new UsageError(
      /long/.test(problem)
        ? `--seed-prefix ${quote(prefix)} is too long for --count ${count}: seed ${quote(seed)} would have ${[...seed].length} characters (allowed: a prefix of at most ${longest} characters, seeds up to ${LIMITS.maxSeedLength})`
        : `--seed-prefix ${quote(prefix)}: ${problem}`,
    );
  }
  const request = readContour(values, { seedFlag: false });
  const look = readLook(values, format, "svg-dir", "csv");
  const job: Job = { params: request.params, viaPoints: request.viaPoints, look };
  const out = text(values, "out");
  if (out === undefined)
    throw new UsageError("batch: --out is required (a file, a new folder for svg-dir, or - for stdout)");
  if (out === "-" && format === "svg-dir")
    throw new UsageError("--out - (stdout) goes with --format jsonl or csv, not svg-dir");

  if (format === "plot-sheet") return writePlotSheet(count, prefix, job, out, values.quiet === true, start);

  // Opened before any work: an --out that cannot be written stops here.
  const dir = format === "svg-dir" ? new AtomicDir(out) : null;
  const file = format === "svg-dir" ? null : out === "-" ? new StdoutSink(process.stdout) : new AtomicFile(out);
  const progress = new Progress(count);
  let done = 0;
  try {
    if (format === "csv") file?.write(BATCH_CSV_HEADER);
    await runPool(
      { job, prefix, first: start, format, dir: dir?.tmp ?? "" },
      {
        count,
        jobs,
        blockSize: blockSize(count, jobs),
        onBlock: (result) => {
          const wait = result.text === "" ? undefined : file?.write(result.text);
          done += result.count;
          progress.update(done);
          return wait ?? undefined;
        },
      },
    );
    file?.commit();
    dir?.commit();
  } catch (error) {
    progress.clear();
    file?.abandon();
    dir?.abandon();
    throw error;
  }
  progress.clear();
  const used = Math.min(jobs, Math.ceil(count / blockSize(count, jobs)));
  const where = out === "-" ? "stdout" : out;
  if (values.quiet !== true) process.stderr.write(`${summary(count, where, progress.elapsed(), used)}\n`);
  return EXIT.ok;
}

/** Loops a plot sheet holds at most (one page). */
const MAX_SHEET = 400;

/** --format plot-sheet: the N loops on one plotter page (A4 landscape), a layer each, on one thread. */
function writePlotSheet(count: number, prefix: string, job: Job, out: string, quiet: boolean, start: number): number {
  if (count > MAX_SHEET)
    throw new UsageError(`--format plot-sheet holds at most ${MAX_SHEET} loops, got --count ${count}`);
  const file = out === "-" ? null : new AtomicFile(out);
  try {
    const loops = Array.from({ length: count }, (_, i) =>
      generate(job.params, `${prefix}-${start + i}`, job.viaPoints),
    );
    const sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape", margin: 10, gutter: 5, seam: 0 });
    if (file === null) process.stdout.write(sheet);
    else {
      file.write(sheet);
      file.commit();
    }
  } catch (error) {
    file?.abandon();
    throw error;
  }
  if (!quiet) process.stderr.write(`${count} loops on one plot sheet: ${out === "-" ? "stdout" : out}\n`);
  return EXIT.ok;
}
