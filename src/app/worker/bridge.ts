// The page's side of the generator worker: numbered requests, latest wins (a reply to anything
// but the newest request is dropped, and a request that has not started yet is replaced), the
// result's buffers taken over as they arrive (transferred, not copied). When no worker can be
// made, or the one made fails to load, the same job runs here instead: the loop still comes,
// only the page waits for it.

import { generatedFromData, type Generated } from "../../core/index.ts";
import type { Trajectory } from "../../core/index.ts";
import type { ScenePolyline } from "../../render/scene/scene.ts";
import { LatestWins } from "./latest.ts";
import type { GenerateReply, GenerateRequest, PolylineData } from "./protocol.ts";
import { generateJob } from "./job.ts";

export type GenerateJob = Omit<GenerateRequest, "id">;

/** What the worker made for drawing besides the loop (nothing when the page generated it). */
export interface Seeds {
  readonly polylines: readonly ScenePolyline[];
  readonly analysis: Trajectory | null;
}

export interface BridgeEvents<J extends GenerateJob> {
  /** The newest request's loop, that request, and the loop's polylines when the worker flattened them. */
  result(generated: Generated, job: J, seeds: Seeds): void;
  /** The newest request failed: the message says why. */
  failed(message: string, job: J): void;
}

/** The worker, bundled by Vite as a module worker next to the page's scripts (any sub-path). */
function makeGeneratorWorker(): Worker {
  return new Worker(new URL("./generator.worker.ts", import.meta.url), { type: "module" });
}

/** A polyline from the worker whose arrays fit together (anything else is flattened here again). */
function wellFormed(line: PolylineData): boolean {
  return (
    line.count >= 2 &&
    line.xy instanceof Float64Array &&
    line.xy.length === 2 * line.count &&
    line.t instanceof Float64Array &&
    line.t.length === line.count &&
    line.segmentStart instanceof Int32Array
  );
}

export class GeneratorBridge<J extends GenerateJob> {
  private worker: Worker | null = null;
  private latest = new LatestWins<J>();
  /** A job to run in the page (the worker was lost), until it runs or is cancelled. */
  private here: J | null = null;
  private disposed = false;
  /** The attempt the newest request's track draw has reached (0: none reported). */
  private reached = 0;

  constructor(
    private readonly events: BridgeEvents<J>,
    private readonly make: () => Worker = makeGeneratorWorker,
  ) {
    this.start();
  }

  private start(): void {
    const make = this.make;
    try {
      const worker = make();
      worker.addEventListener("message", (event: MessageEvent<GenerateReply>) => this.reply(event.data));
      worker.addEventListener("error", (event) => {
        event.preventDefault();
        this.lost();
      });
      worker.addEventListener("messageerror", () => this.lost());
      this.worker = worker;
    } catch {
      this.worker = null;
    }
  }

  /** The attempt a track's draw under way has reached, as last reported (0 before the first report). */
  get attempt(): number {
    return this.pending ? this.reached : 0;
  }

  /** Whether requests go to a worker (otherwise the caller generates in the page). */
  get available(): boolean {
    return this.worker !== null;
  }

  /** Whether the newest request's reply is awaited. */
  get pending(): boolean {
    return this.latest.pending || this.here !== null;
  }

  request(job: J): void {
    if (this.worker === null) return this.runHere(job);
    const send = this.latest.submit(job);
    if (send !== null) this.post(send.id, send.job);
  }

  /** The reply to the requests so far is no longer wanted (the caller has its loop). */
  cancel(): void {
    this.latest.cancel();
    this.here = null;
  }

  /**
   * Stops the generation under way (a track's attempts can take seconds): the worker is ended and
   * a fresh one started; no reply to the requests so far will come. Returns whether one was under way.
   */
  abort(): boolean {
    const was = this.pending;
    this.cancel();
    if (this.worker !== null && was) {
      this.worker.terminate();
      this.worker = null;
      this.latest = new LatestWins<J>();
      this.start();
    }
    return was;
  }

  dispose(): void {
    this.disposed = true;
    this.cancel();
    this.worker?.terminate();
    this.worker = null;
  }

  private post(id: number, job: J): void {
    const request: GenerateRequest = {
      id,
      params: job.params,
      seed: job.seed,
      viaPoints: job.viaPoints,
      track: job.track ?? null,
    };
    try {
      this.worker!.postMessage(request);
    } catch {
      this.lost();
    }
  }

  private reply(reply: GenerateReply): void {
    if ("progress" in reply) {
      if (reply.id === this.latest.newestId) this.reached = reply.progress;
      return;
    }
    this.reached = 0;
    const { accept, job, send } = this.latest.settle(reply.id);
    if (send !== null) this.post(send.id, send.job);
    if (!accept || job === null || this.disposed) return;
    if (!reply.ok) return this.events.failed(reply.message, job);
    let generated: Generated;
    try {
      generated = generatedFromData(reply.data);
      // A drawn track's object (attempts, start, margins) crosses beside the loop's data.
      if (reply.track != null) generated = Object.freeze({ ...generated, track: reply.track });
    } catch (error) {
      return this.events.failed((error as Error).message, job);
    }
    this.events.result(generated, job, {
      polylines: reply.polylines.filter(wellFormed),
      analysis: reply.analysis,
    });
  }

  /** The worker died or never loaded: from now on, generate here. */
  private lost(): void {
    this.worker?.terminate();
    this.worker = null;
    const job = this.latest.abandon();
    if (job !== null) this.runHere(job);
  }

  private runHere(job: J): void {
    this.here = job;
    setTimeout(() => {
      if (this.here !== job || this.disposed) return;
      this.here = null;
      try {
        this.events.result(generateJob(job), job, { polylines: [], analysis: null });
      } catch (error) {
        this.events.failed((error as Error).message, job);
      }
    }, 0);
  }
}
