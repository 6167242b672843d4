// A quick refusal before the exact figures: |κ| sampled on every segment. A sample is never above
// the true largest |κ|, so a sample that breaks the width's or kmax's bound proves the exact test
// would fail too (with a 1e-9 slack for the exact extreme's own rounding); a draw that passes here
// still goes to trackStats. Most failing draws at large n end here, in a few microseconds.

import { curvatureAtSegment } from "../contour/derivatives.ts";
import type { Segments } from "../spline/segments.ts";
import { TRACK_MARGIN } from "./keys.ts";

/** Samples per segment, at the middles of equal slices of its time. */
const SAMPLES = 16;
const SLACK = 1e-9;

/** "curvature" or "kmax" when a sample proves that condition fails, else null. */
export function sampledBendFails(segments: Segments, width: number, kmax: number | null): "curvature" | "kmax" | null {
  let k = 0;
  for (let i = 0; i < segments.count; i++) {
    for (let j = 0; j < SAMPLES; j++) {
      const kappa = Math.abs(curvatureAtSegment(segments, i, (j + 0.5) / SAMPLES));
      // NaN (a stall) is left to the exact test, which names it.
      if (kappa > k) k = kappa;
    }
  }
  if (1 - (k * width) / 2 < TRACK_MARGIN - SLACK) return "curvature";
  if (kmax !== null && 1 - k / kmax < TRACK_MARGIN - SLACK) return "kmax";
  return null;
}
