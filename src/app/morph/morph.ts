// "Morph to next seed": the via points on screen move to the next seed's over a few seconds
// while the tracing point keeps going. Every frame is a loop the core builds from the
// interpolated via points (so C² like any other); none is a document: no undo entry, no URL
// write. Only the end is, one setSeed command, so the history gets one step and the URL the target.
// Up to WORKER_MIN_WORK via points a frame is built in the page (about 1 ms at n = 100); above,
// in a worker of its own, one frame at a time: the page never waits, the morph shows fewer frames,
// and those as often as the page can draw them and keep over 30 frames a second (pace.ts).

import { drawViaPoints, generate, interpolateViaPoints, type Generated, type ViaPoint } from "../../core/index.ts";
import { planMorph, smootherstep, type MorphPlan } from "../../core/internal.ts";
import type { DisplayOptions } from "../../render/index.ts";
import { WORKER_MIN_WORK } from "../stage/loopSource.ts";
import type { DocumentStore, LoopDocument } from "../store/index.ts";
import { GeneratorBridge, type GenerateJob, type Seeds } from "../worker/bridge.ts";
import { FramePace } from "./pace.ts";

/** The panel's "morph time (s)": how long a morph takes. */
export const MORPH_TIME = { label: "morph time (s)", min: 0.1, max: 60, default: 3 } as const;

/** Why `value` cannot be a morph time, naming it (as `shown`) and the allowed range, or null. */
export function morphTimeProblem(value: unknown, shown = String(value)): string | null {
  const ok = typeof value === "number" && value >= MORPH_TIME.min && value <= MORPH_TIME.max;
  return ok ? null : `${MORPH_TIME.label} must be a number from ${MORPH_TIME.min} to ${MORPH_TIME.max}, got ${shown}`;
}

export interface MorphHost {
  readonly store: DocumentStore;
  /** The via points of the loop on screen (a frame's, during a morph). */
  shownViaPoints(): readonly ViaPoint[];
  /**
   * Shows a frame; `retime` maps the tracing point's t on the loop shown so far to t on this one
   * (the first frame may start the same loop at another via point).
   */
  showFrame(generated: Generated, seeds: Seeds | null, retime: ((t: number) => number) | null): void;
  requestDraw(): void;
}

interface Run {
  readonly plan: MorphPlan;
  readonly source: LoopDocument;
  readonly target: string;
  /** requestAnimationFrame time of the first frame; null until it runs. */
  start: number | null;
  first: boolean;
}

export class MorphController {
  /** How long a morph takes, in seconds (MORPH_TIME's range: set through setSeconds). */
  seconds: number = MORPH_TIME.default;
  private run: Run | null = null;
  private bridge: GeneratorBridge<GenerateJob> | null = null;
  private framesShown = 0;
  /** The worker's newest frame, waiting for the pace to allow it. */
  private ready: { generated: Generated; seeds: Seeds } | null = null;
  private readonly pace = new FramePace();

  constructor(private readonly host: MorphHost) {}

  get running(): boolean {
    return this.run !== null;
  }

  /**
   * How the loop shown is drawn: during a large loop's morph with a one-device-pixel curve, which
   * a software rasterizer strokes several times faster than a wider line (each frame is a new
   * curve); the width comes back with the morph's end.
   */
  frameDisplay(display: Readonly<DisplayOptions>, dpr: number): Readonly<DisplayOptions> {
    if (!this.paced || display.lineWidth * dpr <= 1) return display;
    return { ...display, lineWidth: 1 / dpr };
  }

  /** A morph of a large loop is under way: its frames come from the worker at the page's pace. */
  get paced(): boolean {
    const run = this.run;
    return run !== null && run.plan.to.length + run.source.params.randPointCount / 50 >= WORKER_MIN_WORK;
  }

  /** Frames shown since the page started (the browser tests read it). */
  get frames(): number {
    return this.framesShown;
  }

  /** Sets the morph time, or returns why it cannot (the time in use stays). */
  setSeconds(value: unknown): string | null {
    const problem = morphTimeProblem(value);
    if (problem === null) this.seconds = value as number;
    return problem;
  }

  /**
   * Starts a morph from the loop on screen to seed `target`'s loop (the document's parameters);
   * a morph under way is replaced, from where it has got to.
   */
  start(target: string): void {
    const source = this.host.store.document;
    const to = drawViaPoints(source.params, target);
    // No rotation: t keeps its meaning (time from via point 0) from the first frame to the
    // target's own loop, so the tracing point's t, on screen in the readout, never jumps.
    const plan = planMorph(this.host.shownViaPoints(), to, source.params.stepSize, { rotate: false });
    this.bridge?.cancel();
    this.ready = null;
    this.pace.reset();
    this.run = { plan, source, target, start: null, first: true };
    this.host.requestDraw();
  }

  /** Drops the morph under way, if any; returns whether there was one (its frame is still shown). */
  cancel(): boolean {
    const had = this.run !== null;
    this.run = null;
    this.ready = null;
    this.bridge?.cancel();
    return had;
  }

  /** One animation frame at time `now` (ms): the next frame built, or the target made the document. */
  frame(now: number): void {
    const run = this.run;
    if (run === null) return;
    run.start ??= now;
    const may = this.pace.tick(now);
    const u = Math.min(1, (now - run.start) / (this.seconds * 1000));
    if (u >= 1) {
      this.cancel();
      // The one change the morph makes to the document: one undo step, and the URL follows.
      this.host.store.dispatch({ type: "setSeed", seed: run.target });
      return;
    }
    const { params, seed } = run.source;
    const via = () => interpolateViaPoints(run.plan.from, run.plan.to, smootherstep(u));
    if (!this.paced) {
      // A small loop: built and drawn within the frame, every frame.
      this.show(run, generate(params, seed, via()), null);
    } else {
      const ready = this.ready;
      if (may && ready !== null) {
        this.ready = null;
        this.show(run, ready.generated, ready.seeds);
        this.pace.shown();
      } else if (may && ready === null && !this.frameBridge().pending) {
        // One frame in the worker at a time, asked for once the page may show it: while the
        // page catches up after a frame, the worker leaves it the machine.
        this.frameBridge().request({ params, seed, viaPoints: via() });
      }
    }
    this.host.requestDraw();
  }

  dispose(): void {
    this.run = null;
    this.ready = null;
    this.bridge?.dispose();
    this.bridge = null;
  }

  private show(run: Run, generated: Generated, seeds: Seeds | null): void {
    if (this.run !== run) return;
    this.host.showFrame(generated, seeds, run.first ? run.plan.fromTime : null);
    run.first = false;
    this.framesShown++;
  }

  private frameBridge(): GeneratorBridge<GenerateJob> {
    this.bridge ??= new GeneratorBridge<GenerateJob>({
      result: (generated, _job, seeds) => {
        if (this.run === null) return;
        this.ready = { generated, seeds }; // shown at an animation frame the pace allows
        this.host.requestDraw();
      },
      // A frame that cannot be built is skipped: the next one is asked for at the next frame.
      failed: () => undefined,
    });
    return this.bridge;
  }
}
