// K worker threads over blocks of consecutive seeds, with results handed on in seed order.
// At most a few blocks per worker are ahead of the writer, so memory stays flat in the count.

import { Worker } from "node:worker_threads";
import { UsageError } from "./errors.ts";
import type { BatchFormat, Job } from "./formats.ts";
import type { FileFormat } from "./trackFormats.ts";

export interface WorkerSetup {
  job: Job;
  prefix: string;
  /** The first seed's index (--start): block loops i are seeds prefix-(first + i). */
  first: number;
  format: Exclude<BatchFormat, "plot-sheet"> | FileFormat;
  /** svg-dir and the file formats: the (temporary) folder the workers write into. */
  dir: string;
  /** --seeds a,b,c: the seeds themselves (then `first` is 0 and `prefix` unused). */
  seeds?: readonly string[];
  /** The file formats' flags (--vmax, --scale, --ds, …), as given. */
  flags?: Record<string, string | boolean | undefined>;
  /** --skip-invalid: a seed with no valid track is counted and left out instead of failing the batch. */
  skipInvalid?: boolean;
}

export interface BlockRequest {
  block: number;
  start: number;
  end: number;
}

export interface BlockResult {
  block: number;
  text: string;
  count: number;
  error?: string;
  /** The error is the command line's (a bad value, or a seed with no valid track): exit status 2. */
  usage?: boolean;
  /** Seeds left out by --skip-invalid, in order. */
  skipped?: string[];
}

/** The worker module: lib/cli-worker.js when built (this file is lib/cli/pool.js), src/cli/worker.ts under tsx. */
function workerUrl(): URL {
  return new URL(import.meta.url.endsWith(".ts") ? "./worker.ts" : "../cli-worker.js", import.meta.url);
}

export interface PoolRun {
  count: number;
  jobs: number;
  blockSize: number;
  /** Called in seed order, once per block; a promise holds back new blocks until it settles. */
  onBlock: (result: BlockResult) => void | Promise<void>;
}

/** A worker thread; under tsx (development) it registers tsx itself, which workers do not inherit. */
function startWorker(setup: WorkerSetup): Worker {
  const url = workerUrl();
  if (!url.pathname.endsWith(".ts")) return new Worker(url, { workerData: setup });
  const code = `import("tsx/esm/api").then((tsx) => { tsx.register(); return import(${JSON.stringify(url.href)}); })`;
  return new Worker(code, { eval: true, workerData: setup });
}

/** Live pools, so that an interrupt can stop their threads at once. */
const live = new Set<Worker>();

export function terminateAll(): void {
  for (const worker of live) void worker.terminate();
  live.clear();
}

/** Runs the whole batch; resolves when every block has been handed to onBlock in order. */
export function runPool(setup: WorkerSetup, run: PoolRun): Promise<void> {
  const blocks = Math.ceil(run.count / run.blockSize);
  const jobs = Math.max(1, Math.min(run.jobs, blocks));
  const ahead = 4 * jobs;
  const workers: Worker[] = [];
  const results = new Map<number, BlockResult>();
  const idle: Worker[] = [];
  let issued = 0;
  let written = 0;
  /** Set while the writer asks to wait (a full pipe): no new blocks meanwhile. */
  let gate: Promise<void> | null = null;

  return new Promise<void>((resolve, reject) => {
    let settled = false;
    const finish = (error?: Error) => {
      if (settled) return;
      settled = true;
      for (const worker of workers) {
        live.delete(worker);
        void worker.terminate();
      }
      if (error === undefined) resolve();
      else reject(error);
    };
    const canIssue = () => gate === null && issued < blocks && issued < written + ahead;
    const kick = () => {
      while (idle.length > 0 && canIssue()) feed(idle.pop() as Worker);
    };
    const feed = (worker: Worker) => {
      if (!canIssue()) {
        idle.push(worker);
        return;
      }
      const start = issued * run.blockSize;
      const request: BlockRequest = { block: issued, start, end: Math.min(run.count, start + run.blockSize) };
      issued++;
      worker.postMessage(request);
    };
    const onResult = (worker: Worker, result: BlockResult) => {
      if (settled) return;
      if (result.error !== undefined) {
        finish(result.usage === true ? new UsageError(result.error) : new Error(result.error));
        return;
      }
      results.set(result.block, result);
      try {
        for (let next = results.get(written); next !== undefined; next = results.get(written)) {
          results.delete(written);
          written++;
          const wait = run.onBlock(next);
          if (wait !== undefined) {
            const held = wait.then(
              () => {
                if (gate === held) gate = null;
                kick();
              },
              (error: unknown) => finish(error as Error),
            );
            gate = held;
          }
        }
      } catch (error) {
        finish(error as Error);
        return;
      }
      if (written === blocks) {
        finish();
        return;
      }
      feed(worker);
      kick();
    };
    for (let k = 0; k < jobs; k++) {
      const worker = startWorker(setup);
      live.add(worker);
      workers.push(worker);
      worker.on("message", (result: BlockResult) => onResult(worker, result));
      worker.on("error", (error) => finish(error));
      worker.on("exit", (code) => {
        if (!settled && code !== 0) finish(new Error(`a worker thread stopped (exit code ${code})`));
      });
      feed(worker);
    }
  });
}
