// The widget's `morph` mode: from the loop the attributes describe, morph to the next seed, then
// the next, forever, each morph taking the attribute's seconds (no pause between: the loop is
// always on its way somewhere). The seeds are morphSeedAt(seed, 1), morphSeedAt(seed, 2), … (a
// word drawn from seedrandom(`${seed}/morph/${k}`)), so the same attributes show the same
// sequence on every page. Each frame is the core's loop through the interpolated via points,
// built on the page's thread (the widget has no worker): above MAX_MORPH_VIA_POINTS a frame
// would hold the page too long, and the mode stays off, with a warning.

import {
  drawViaPoints,
  generate,
  interpolateViaPoints,
  toQuery,
  type ContourParams,
  type Generated,
} from "../../core/index.ts";
import { morphSeedAt, planMorph, smootherstep, type MorphPlan } from "../../core/internal.ts";
import { MAX_FRAME_STEP } from "../../render/index.ts";

/** What a cycle needs of the widget's configuration (attributes.ts's WidgetConfig has it). */
export interface MorphConfig {
  readonly params: ContourParams;
  readonly seed: string;
}

/** About 15 ms a frame to build and flatten (0.45 ms at n = 5, 6 ms at n = 100). */
export const MAX_MORPH_VIA_POINTS = 200;

export interface MorphCycleHost {
  /**
   * Shows a loop; `retime` maps the tracing point's t on the loop shown so far to t on this one;
   * `query` is the share query of a seed's loop reached (null for the frames between).
   */
  show(generated: Generated, retime: ((t: number) => number) | null, query: string | null): void;
  warn(message: string): void;
}

interface Leg {
  readonly plan: MorphPlan;
  /** The seed it ends on, and which of the cycle it is. */
  readonly target: string;
  readonly index: number;
  /** Seconds of it run so far. */
  elapsed: number;
  first: boolean;
}

export class MorphCycle {
  private seconds: number | null = null;
  private config: MorphConfig | null = null;
  /** The loop the current leg starts from (the attributes' loop, then each target reached). */
  private from: Generated | null = null;
  private leg: Leg | null = null;
  private lastNow: number | null = null;

  constructor(private readonly host: MorphCycleHost) {}

  get active(): boolean {
    return this.leg !== null;
  }

  /**
   * The attributes' loop and morph time, after each update: a new loop or a new time starts the
   * cycle again from that loop (the same loop and time leave a cycle under way alone).
   */
  configure(seconds: number | null, config: MorphConfig, generated: Generated, changed: boolean): void {
    const same = !changed && seconds === this.seconds && this.config !== null;
    this.config = config;
    if (same) return;
    this.seconds = seconds;
    this.leg = null;
    this.from = generated;
    if (seconds === null) return;
    const n = generated.contour.viaPointCount;
    if (n > MAX_MORPH_VIA_POINTS) {
      this.host.warn(
        `attribute morph is off for n = ${n}: frames are built on the page's thread (allowed: n up to ${MAX_MORPH_VIA_POINTS})`,
      );
      this.seconds = null;
      return;
    }
    this.startLeg(1);
  }

  /** The frames stopped for a while (paused, off screen): the next one continues without a jump. */
  resetClock(): void {
    this.lastNow = null;
  }

  /** One animation frame while the widget plays: the next frame of the morph, or the next leg. */
  frame(now: number): void {
    const leg = this.leg;
    if (leg === null || this.seconds === null || this.config === null) return;
    const dt = this.lastNow === null ? 0 : Math.min(MAX_FRAME_STEP, Math.max(0, (now - this.lastNow) / 1000));
    this.lastNow = now;
    leg.elapsed += dt;
    const u = Math.min(1, leg.elapsed / this.seconds);
    const { params, seed } = this.config;
    if (u >= 1) {
      // The target itself, as generate makes it for that seed: the next leg starts from it.
      const reached = generate(params, leg.target);
      this.host.show(reached, leg.first ? leg.plan.fromTime : null, toQuery(params, leg.target));
      this.from = reached;
      this.startLeg(leg.index + 1);
      return;
    }
    const via = interpolateViaPoints(leg.plan.from, leg.plan.to, smootherstep(u));
    this.host.show(generate(params, seed, via), leg.first ? leg.plan.fromTime : null, null);
    leg.first = false;
  }

  private startLeg(index: number): void {
    const config = this.config!;
    const from = this.from!;
    const target = morphSeedAt(config.seed, index);
    const to = drawViaPoints(config.params, target);
    const plan = planMorph(from.contour.viaPoints, to, from.params.stepSize);
    this.leg = { plan, target, index, elapsed: 0, first: true };
  }
}
