// `quintic-loops batch`: N loops with seeds P-0 … P-(N−1) on K worker threads, written in seed
// order as they come (memory flat in N), to a temporary file or folder renamed when complete.

import { availableParallelism } from "node:os";
import { LIMITS, seedProblem, toPlotSheet } from "../core/index.ts";
import { BATCH_OPTIONS, choice, readFlags, text, wholeNumber } from "./args.ts";
import { mergeQueryFlags, readContour } from "./contour.ts";
import { EXIT, quote, UsageError } from "./errors.ts";
import { BATCH_CSV_HEADER, BATCH_FORMATS, generateLoop, svgFileName, type Job } from "./formats.ts";
import { readLook } from "./generate.ts";
import { BATCH_HELP } from "./help.ts";
import { AtomicDir, AtomicFile } from "./output.ts";
import { runPool } from "./pool.ts";
import { Progress, summary } from "./progress.ts";
import { readLimits } from "./drive.ts";
import { checkTrackFlags, FILE_FORMATS, isFileFormat, isNoTrack, positive, readTrack } from "./trackFormats.ts";

/** Seeds a --seeds list holds at most. */
export const MAX_SEED_LIST = 100_000;

/** --seeds a,b,c: each checked, none twice, no two writing the same file name. */
function readSeedList(raw: string, values: Record<string, unknown>): string[] {
  for (const flag of ["count", "seed-prefix", "start"]) {
    if (values[flag] !== undefined) throw new UsageError(`--seeds lists the seeds itself; leave out --${flag}`);
  }
  const seeds = raw.split(",");
  if (seeds.length > MAX_SEED_LIST)
    throw new UsageError(`--seeds lists ${seeds.length} seeds, more than the ${MAX_SEED_LIST} allowed`);
  const names = new Map<string, string>();
  for (const seed of seeds) {
    const problem = seedProblem(seed);
    if (problem !== null) throw new UsageError(`--seeds: seed ${quote(seed)}: ${problem}`);
    const name = svgFileName(seed);
    const other = names.get(name);
    if (other === seed) throw new UsageError(`--seeds lists ${quote(seed)} twice`);
    if (other !== undefined)
      throw new UsageError(`--seeds: ${quote(other)} and ${quote(seed)} would have the same file name ${quote(name)}`);
    names.set(name, seed);
  }
  return seeds;
}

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
  const seedList = text(values, "seeds");
  const seeds = seedList === undefined ? undefined : readSeedList(seedList, values);
  if (values.count === undefined && seeds === undefined)
    throw new UsageError(`batch: --count is required (a whole number from 1 to ${MAX_COUNT}), or --seeds a,b,c`);
  const count = seeds?.length ?? wholeNumber(values, "count", 1, MAX_COUNT, 1);
  const format = choice(values, "format", [...BATCH_FORMATS, ...FILE_FORMATS], "jsonl");
  const cores = availableParallelism();
  const jobs = wholeNumber(values, "jobs", 1, MAX_JOBS, cores);
  const prefix = text(values, "seed-prefix") ?? "loop";
  // --start K: seeds P-K … P-(K+N−1), so that a job array can split one batch into parts.
  const start = wholeNumber(values, "start", 0, MAX_COUNT, 0);
  const last = `-${start + count - 1}`;
  for (const seed of seeds === undefined ? [`${prefix}-${start}`, `${prefix}-${start + count - 1}`] : []) {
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
  mergeQueryFlags(values, request);
  const look = readLook(values, format, "svg-dir", "csv");
  checkTrackFlags(values, format);
  const track = readTrack(values, request.params);
  if (track !== null && request.viaPoints !== null)
    throw new UsageError("--track draws its own via points (the format's rule for tracks); leave out --via");
  if (values["skip-invalid"] === true && track === null)
    throw new UsageError("--skip-invalid goes with --track (only a track can have no valid draw)");
  if (isFileFormat(format)) readLimits(values);
  const job: Job = { params: request.params, viaPoints: request.viaPoints, look, track };
  const skipInvalid = values["skip-invalid"] === true;
  const out = text(values, "out");
  if (out === undefined)
    throw new UsageError("batch: --out is required (a file, a new folder for svg-dir, or - for stdout)");
  const toDir = format === "svg-dir" || isFileFormat(format);
  if (out === "-" && toDir)
    throw new UsageError(`--out - (stdout) goes with --format jsonl or csv, not ${format} (a folder of files)`);
  const seedAt = (i: number) => seeds?.[i] ?? `${prefix}-${start + i}`;

  if (format === "plot-sheet")
    return writePlotSheet(
      count,
      seedAt,
      job,
      out,
      values.quiet === true,
      skipInvalid,
      seeds === undefined ? `--count ${count}` : `${count} seeds in --seeds`,
      {
        labels: values.labels === true,
        labelHeight: positive(values, "label-height"),
        margin: positive(values, "margin", true) ?? 10,
        gutter: positive(values, "gutter", true) ?? 5,
      },
    );

  // Opened before any work: an --out that cannot be written stops here.
  const dir = toDir ? new AtomicDir(out) : null;
  const file = toDir ? null : out === "-" ? new StdoutSink(process.stdout) : new AtomicFile(out);
  const progress = new Progress(count);
  let done = 0;
  const skipped: string[] = [];
  try {
    if (format === "csv") file?.write(BATCH_CSV_HEADER);
    await runPool(
      {
        job,
        prefix,
        first: start,
        format: format as Exclude<typeof format, "plot-sheet">,
        dir: dir?.tmp ?? "",
        ...(seeds === undefined ? {} : { seeds }),
        flags: values,
        skipInvalid,
      },
      {
        count,
        jobs,
        blockSize: blockSize(count, jobs),
        onBlock: (result) => {
          const wait = result.text === "" ? undefined : file?.write(result.text);
          done += result.count;
          if (result.skipped !== undefined) skipped.push(...result.skipped);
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
  if (values.quiet !== true)
    process.stderr.write(`${summary(count - skipped.length, where, progress.elapsed(), used)}\n`);
  if (skipped.length > 0) process.stderr.write(`${skippedLine(skipped, count)}\n`);
  return EXIT.ok;
}

/** --skip-invalid's report: how many seeds had no valid track, and the first of them. */
function skippedLine(skipped: readonly string[], count: number): string {
  const shown = skipped.slice(0, 5).map(quote).join(", ");
  const more = skipped.length > 5 ? ` and ${skipped.length - 5} more` : "";
  return `skipped ${skipped.length} of ${count} seeds with no valid track (--skip-invalid): ${shown}${more}`;
}

/** Loops a plot sheet holds at most (one page). */
const MAX_SHEET = 400;

/** --format plot-sheet: the N loops on one plotter page (A4 landscape), a layer each, on one thread. */
function writePlotSheet(
  count: number,
  seedAt: (i: number) => string,
  job: Job,
  out: string,
  quiet: boolean,
  skipInvalid: boolean,
  given: string,
  page: { labels: boolean; labelHeight: number | undefined; margin: number; gutter: number },
): number {
  if (count > MAX_SHEET) throw new UsageError(`--format plot-sheet holds at most ${MAX_SHEET} loops, got ${given}`);
  const file = out === "-" ? null : new AtomicFile(out);
  const skipped: string[] = [];
  try {
    const loops = [];
    for (let i = 0; i < count; i++) {
      try {
        loops.push(generateLoop(job, seedAt(i)));
      } catch (error) {
        if (!(skipInvalid && error instanceof UsageError && isNoTrack(error.message))) throw error;
        skipped.push(seedAt(i));
      }
    }
    if (loops.length === 0)
      throw new UsageError(
        `no seed of the ${count} has a valid track (--skip-invalid skipped them all): nothing to draw`,
      );
    let sheet: string;
    try {
      sheet = toPlotSheet(loops, { size: "A4", orientation: "landscape", seam: 0, ...page });
    } catch (error) {
      // The core's sentence names the option and its range (a margin too wide for the page…).
      if (error instanceof RangeError || error instanceof TypeError) throw new UsageError(error.message);
      throw error;
    }
    if (file === null) process.stdout.write(sheet);
    else {
      file.write(sheet);
      file.commit();
    }
  } catch (error) {
    file?.abandon();
    throw error;
  }
  if (!quiet)
    process.stderr.write(`${loopCount(count - skipped.length)} on one plot sheet: ${out === "-" ? "stdout" : out}\n`);
  if (skipped.length > 0) process.stderr.write(`${skippedLine(skipped, count)}\n`);
  return EXIT.ok;
}

const loopCount = (n: number) => (n === 1 ? "1 loop" : `${n} loops`);
