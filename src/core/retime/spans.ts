// The retimed lap as spans of arc length, each inside one segment and of one kind: at top
// speed (u = vmax²), at the lateral limit (u = alat/|κ|), full throttle (u rising as
// u0 + 2·along·(s − s0)) or braking (u falling as u0 − 2·adec·(s − s0)), u = v². The lateral
// spans carry Chebyshev panels (chebyshev.ts) of the time and the length from their start.

/** The four phases, as docs/format.md and the profile name them. */
export const PHASE_KINDS = ["topSpeed", "lateral", "throttle", "braking"] as const;
/** A phase of a retimed lap: at top speed, at the lateral limit, full throttle or braking. */
export type PhaseKind = (typeof PHASE_KINDS)[number];
export const TOP_SPEED = 0;
export const LATERAL = 1;
export const THROTTLE = 2;
export const BRAKING = 3;

/** Numbers a panel: w0, w1, t0, s0, then the time's and the length's antiderivatives (18 each). */
export const PANEL_STRIDE = 4 + 36;

/** The spans and panels as typed arrays, in order of s around the lap. */
export interface Spans {
  readonly count: number;
  readonly kind: Uint8Array;
  readonly segment: Int32Array;
  readonly w0: Float64Array;
  readonly w1: Float64Array;
  readonly s0: Float64Array;
  readonly s1: Float64Array;
  /** u = v² at the span's ends. */
  readonly u0: Float64Array;
  readonly u1: Float64Array;
  /** Retimed time at the span's start; t0[count] is the lap time. */
  readonly t0: Float64Array;
  /** A lateral span's panels start at offset firstPanel[k] of panels (−1 for other kinds). */
  readonly firstPanel: Int32Array;
  readonly panelCount: Int32Array;
  /** PANEL_STRIDE numbers a panel; a panel's t0 is from its span's start. */
  readonly panels: Float64Array;
}

/** Grows while the spans are found, then becomes a Spans. */
export class SpanList {
  kind: number[] = [];
  segment: number[] = [];
  w0: number[] = [];
  w1: number[] = [];
  s0: number[] = [];
  s1: number[] = [];
  u0: number[] = [];
  u1: number[] = [];
  duration: number[] = [];
  firstPanel: number[] = [];
  panelCount: number[] = [];
  panels: number[] = [];

  get count(): number {
    return this.kind.length;
  }

  /**
   * Adds a span, or extends the last one when it continues it (same kind and segment; not a
   * lateral one, whose panels are its own, nor one with nodes). `duration`: its time; a lateral
   * span's panels are the last `panels` added (lateralPanels.ts), `stride` numbers each (an
   * ellipse pass's nodes: ellipseOde.ts's NODE_STRIDE).
   */
  push(
    kind: number,
    segment: number,
    w0: number,
    w1: number,
    s0: number,
    s1: number,
    u0: number,
    u1: number,
    duration: number,
    panels = 0,
    stride = PANEL_STRIDE,
  ): void {
    const last = this.kind.length - 1;
    if (
      last >= 0 &&
      kind !== LATERAL &&
      panels === 0 &&
      this.panelCount[last] === 0 &&
      this.kind[last] === kind &&
      this.segment[last] === segment &&
      this.w1[last] === w0
    ) {
      this.w1[last] = w1;
      this.s1[last] = s1;
      this.u1[last] = u1;
      this.duration[last] += duration;
      return;
    }
    this.duration.push(duration);
    this.firstPanel.push(panels > 0 ? this.panels.length - panels * stride : -1);
    this.panelCount.push(panels);
    this.kind.push(kind);
    this.segment.push(segment);
    this.w0.push(w0);
    this.w1.push(w1);
    this.s0.push(s0);
    this.s1.push(s1);
    this.u0.push(u0);
    this.u1.push(u1);
  }

  /** The spans, their start times summed; the last span ends at lapTime. */
  finish(lapTime: number): Spans {
    const count = this.kind.length;
    const t0 = new Float64Array(count + 1);
    for (let k = 0, t = 0; k < count; k++) {
      t0[k] = t;
      t += this.duration[k];
    }
    t0[count] = lapTime;
    return {
      count: this.kind.length,
      kind: Uint8Array.from(this.kind),
      segment: Int32Array.from(this.segment),
      w0: Float64Array.from(this.w0),
      w1: Float64Array.from(this.w1),
      s0: Float64Array.from(this.s0),
      s1: Float64Array.from(this.s1),
      u0: Float64Array.from(this.u0),
      u1: Float64Array.from(this.u1),
      t0,
      firstPanel: Int32Array.from(this.firstPanel),
      panelCount: Int32Array.from(this.panelCount),
      panels: Float64Array.from(this.panels),
    };
  }
}

/** The span holding s (the last whose s0 ≤ s), by bisection. */
export function spanAt(spans: Spans, s: number): number {
  return lastAtMost(spans.s0, spans.count, s);
}

/** The span holding retimed time t (the last whose t0 ≤ t). */
export function spanAtTime(spans: Spans, t: number): number {
  return lastAtMost(spans.t0, spans.count, t);
}

/** The last of values[0 … count − 1] (ascending) that is ≤ x, by bisection (0 if none). */
function lastAtMost(values: ArrayLike<number>, count: number, x: number): number {
  let lo = 0;
  let hi = count - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (values[mid] <= x) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
