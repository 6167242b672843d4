// retime(): the periodic maximal speed profile of a loop under docs/format.md's limits, as an object
// that answers at any arc length or retimed time. The spans come from boxPasses.ts (box grip)
// or ellipsePasses.ts (the friction ellipse); profileReader.ts reads them.

import type { Contour } from "../contour/contour.ts";
import { checkContour, type ContourData } from "../contour/contourData.ts";
import { curvatureAtSegment } from "../contour/derivatives.ts";
import { locate } from "../arcLength/table.ts";
import { wrapModulo } from "../math/wrap.ts";
import { show } from "../params/show.ts";
import { boxSpans } from "./boxPasses.ts";
import { ellipseSpans } from "./ellipsePasses.ts";
import { SegmentShape } from "./geometry.ts";
import { checkRetimeLimits, givenLimits, type CheckedLimits, type RetimeLimits } from "./limits.ts";
import { ProfileReader } from "./profileReader.ts";
import { registerProfile } from "./record.ts";
import { PHASE_KINDS, spanAt, spanAtTime, type PhaseKind, type Spans } from "./spans.ts";

/** A stretch of the lap in one phase, from s = from to s = to (to > from). */
export interface Phase {
  readonly kind: PhaseKind;
  readonly from: number;
  readonly to: number;
}

/**
 * A loop driven as fast as its limits allow (docs/format.md's Retiming): the speed v(s) on the exact
 * arc length, periodic (the lap ends at the speed it starts with), and its timing.
 */
export interface SpeedProfile {
  /** The limits as given (keys that were set). */
  readonly limits: RetimeLimits;
  /** L, the loop's length. */
  readonly length: number;
  /** ∮ ds / v(s): the time of one retimed lap (exact to 1e-6 relative; in practice ~1e-12). */
  readonly lapTime: number;
  /**
   * The phases in order of s over [0, L): "throttle" (accelerating at along), "braking" (at
   * adec), "lateral" (at the lateral limit, v²|κ| = alat), "topSpeed" (at vmax). One that
   * runs through s = 0 is two intervals, one ending at L and one starting at 0.
   */
  readonly phases: readonly Phase[];
  /** @param s - arc length, any finite number (taken modulo L) @returns v at s */
  speedAt(s: number): number;
  /** @param s - arc length (taken modulo L) @returns the ceiling min(vmax, √(alat/|κ|)) at s (0 at a stall) */
  ceilingAt(s: number): number;
  /** @param s - arc length (taken modulo L) @returns the retimed time from s = 0 to s, in [0, lapTime) */
  timeAt(s: number): number;
  /** @param t - retimed time (taken modulo the lap time) @returns the arc length reached at t */
  lengthAtTime(t: number): number;
}

function checkFinite(name: string, value: unknown): number {
  if (typeof value !== "number" || !Number.isFinite(value)) {
    throw new TypeError(`${name} must be a finite number, got ${show(value)}`);
  }
  return value;
}

function phasesOf(spans: Spans): Phase[] {
  const out: { kind: PhaseKind; from: number; to: number }[] = [];
  for (let k = 0; k < spans.count; k++) {
    const kind = PHASE_KINDS[spans.kind[k]];
    const from = spans.s0[k];
    const to = spans.s1[k];
    if (!(to > from)) continue;
    const last = out[out.length - 1];
    if (last !== undefined && last.kind === kind) last.to = to;
    else out.push({ kind, from, to });
  }
  return out.map((p) => Object.freeze(p));
}

/** The spans of a checked contour and limits. */
export function buildSpans(data: ContourData, limits: CheckedLimits): Spans {
  if (!(data.arcLength.length > 0)) {
    throw new RangeError(
      "this loop has length 0 (every via point is the same point at rest): it has no retimed lap; move a via point or give it a velocity",
    );
  }
  if (limits.grip === "ellipse") {
    const stall = firstStall(data);
    // The ellipse's passes are not yet right where the loop stops (a cusp): refuse rather than
    // give a wrong lap. The box passes handle stalls.
    if (stall !== null) {
      throw new RangeError(
        `grip=ellipse cannot retime a loop that stops (its speed is 0 at t = ${show(stall)}): use grip=box, or give the via points a velocity`,
      );
    }
    return ellipseSpans(data, limits);
  }
  return boxSpans(data, limits);
}

/** The time of the loop's first stall (speed 0), or null when it never stops. */
function firstStall(data: ContourData): number | null {
  const shape = new SegmentShape();
  for (let i = 0; i < data.count; i++) {
    shape.load(data, i);
    const stalls = shape.stalls();
    if (stalls.length > 0) return (i + Math.min(...stalls)) * data.stepSize;
  }
  return null;
}

/**
 * The loop driven as fast as the limits allow: the largest speed at each s that respects every
 * limit (top speed, lateral v²|κ| ≤ alat, forward and braking limits, box or friction-ellipse
 * grip), periodic, on the exact arc length (docs/format.md's Retiming).
 *
 * @param contour - the contour
 * @param limits - vmax (required), alat, along, adec (default along), grip ("box" or
 *   "ellipse"); each number from 1e-9 to 1e9
 * @returns the speed profile
 * @throws TypeError or RangeError with a sentence naming the value and what is allowed, or
 *   saying that a loop of length 0 has no retimed lap
 * @example
 * const profile = retime(generate({}, "misty-heron-42").contour, { vmax: 30, alat: 9.81, along: 3 });
 * profile.lapTime; // seconds for one lap
 * profile.speedAt(100); // v 100 units along
 */
export function retime(contour: Contour, limits: RetimeLimits): SpeedProfile {
  const data = checkContour(contour);
  const checked = checkRetimeLimits(limits);
  const spans = buildSpans(data, checked);
  const reader = new ProfileReader(data, checked, spans);
  const L = data.arcLength.length;
  const lapTime = spans.t0[spans.count];
  const at = { segment: 0, w: 0 };
  const profile: SpeedProfile = Object.freeze({
    limits: Object.freeze(givenLimits(checked)),
    length: L,
    lapTime,
    phases: Object.freeze(phasesOf(spans)),
    speedAt(s: number): number {
      const r = wrapModulo(checkFinite("s", s), L);
      const k = spanAt(spans, r);
      reader.place(k, r);
      return Math.sqrt(reader.squaredSpeed(k, r));
    },
    ceilingAt(s: number): number {
      locate(data.arcLength, checkFinite("s", s), at);
      const c = curvatureAtSegment(data, at.segment, at.w);
      if (c !== c) return 0;
      const lateral = Math.sqrt(checked.alat / Math.abs(c));
      return lateral < checked.vmax ? lateral : checked.vmax;
    },
    timeAt(s: number): number {
      const r = wrapModulo(checkFinite("s", s), L);
      const k = spanAt(spans, r);
      reader.place(k, r);
      const t = reader.timeAt(k, r, Math.sqrt(reader.squaredSpeed(k, r)));
      return t < lapTime ? t : 0;
    },
    lengthAtTime(t: number): number {
      const r = wrapModulo(checkFinite("t", t), lapTime);
      reader.lengthAtTime(spanAtTime(spans, r), r);
      return reader.s < L ? reader.s : 0;
    },
  });
  registerProfile(profile, reader);
  return profile;
}
