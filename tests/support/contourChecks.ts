// Checks a contour must pass whatever made it (a seed, a hand edit, a morph's frame): SPEC's
// continuity at every via point, the wrap included.

import { expect } from "vitest";
import type { Contour } from "../../src/core/index.ts";
import { contourSegments } from "../../src/core/internal.ts";
import { quintic, quinticSecondDerivative, quinticSlope, SEGMENT_STRIDE } from "../../src/core/spline/segments.ts";

/** Largest speed and |acceleration| over the lap, sampled densely, via points included. */
export function scales(contour: Contour) {
  let speed = 0;
  let acc = 0;
  const samples = 64 * contour.viaPointCount;
  for (let k = 0; k < samples; k++) {
    const t = (k / samples) * contour.period;
    const v = contour.velocityAt(t);
    const a = contour.accelerationAt(t);
    speed = Math.max(speed, Math.sqrt(v.x * v.x + v.y * v.y));
    acc = Math.max(acc, Math.sqrt(a.x * a.x + a.y * a.y));
  }
  const b = contour.bounds;
  return { size: Math.max(b.maxX - b.minX, b.maxY - b.minY), speed, acc };
}

/** Closed and C² at every via point, the wrap included, within SPEC.md's tolerances. */
export function expectC2(contour: Contour): void {
  const { coef, stepSize: T, count: n } = contourSegments(contour);
  const { size, speed, acc } = scales(contour);
  for (let i = 0; i < n; i++) {
    const o = i * SEGMENT_STRIDE;
    const next = ((i + 1) % n) * SEGMENT_STRIDE;
    for (const axis of [0, 6]) {
      const dp = Math.abs(quintic(coef, o + axis, 1) - quintic(coef, next + axis, 0));
      const dv = Math.abs(quinticSlope(coef, o + axis, 1) - quinticSlope(coef, next + axis, 0)) / T;
      const da =
        Math.abs(quinticSecondDerivative(coef, o + axis, 1) - quinticSecondDerivative(coef, next + axis, 0)) / (T * T);
      expect(dp).toBeLessThanOrEqual(1e-9 * size);
      expect(dv).toBeLessThanOrEqual(1e-9 * speed);
      expect(da).toBeLessThanOrEqual(1e-9 * acc);
    }
  }
}
