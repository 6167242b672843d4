// A track's two edges: the centre line offset by ±w/2 along its left normal, sampled evenly in
// arc length from a chosen start (a track's files begin at its start pose). One pass fills plain
// typed arrays, so the renderer, the map rasteriser and the SVG writer share the same points.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { curvatureAtTime } from "../contour/derivatives.ts";
import { timeAtLength, writePointAt, writeVelocityAt } from "../contour/evaluate.ts";

/** The sampled edges: x, y interleaved; `left` is on the left of the direction of travel. */
export interface TrackEdges {
  readonly count: number;
  /** Arc length of each sample, from the start (0 … L, not including L). */
  readonly s: Float64Array;
  readonly centre: Float64Array;
  readonly left: Float64Array;
  readonly right: Float64Array;
  /** Signed curvature of the centre line at each sample (NaN where the speed is 0). */
  readonly curvature: Float64Array;
}

/**
 * Samples the centre line and its edges at `count` points evenly in arc length.
 * @param contour - the centre line
 * @param width - the track's width w (> 0)
 * @param count - samples, at least 3 (default: one per w/4 of length, 256 … 20 000)
 * @param startS - the arc length of the first sample (default 0: t = 0)
 * @returns the samples' arc lengths, the centre line, both edges and the signed curvature
 * @throws RangeError on a width that is not a positive number or fewer than 3 samples
 */
export function trackEdges(contour: Contour, width: number, count?: number, startS = 0): TrackEdges {
  const data = checkContour(contour);
  const L = data.arcLength.length;
  if (!(width > 0) || !Number.isFinite(width))
    throw new RangeError(`track width must be a number above 0, got ${width}`);
  const N = count ?? Math.min(20_000, Math.max(256, Math.ceil((4 * L) / width)));
  if (!Number.isInteger(N) || N < 3) throw new RangeError(`edge samples must be an integer of at least 3, got ${N}`);
  const s = new Float64Array(N);
  const centre = new Float64Array(2 * N);
  const left = new Float64Array(2 * N);
  const right = new Float64Array(2 * N);
  const curvature = new Float64Array(N);
  const half = 0.5 * width;
  const out = new Float64Array(4);
  for (let k = 0; k < N; k++) {
    let at = startS + (k * L) / N;
    if (at >= L) at -= L;
    const t = timeAtLength(data, at);
    writePointAt(data, t, out, 0);
    writeVelocityAt(data, t, out, 2);
    const len = Math.sqrt(out[2] * out[2] + out[3] * out[3]);
    // At a stall the normal is undefined: the edges meet the centre line there.
    const nx = len > 0 ? -out[3] / len : 0;
    const ny = len > 0 ? out[2] / len : 0;
    s[k] = (k * L) / N;
    centre[2 * k] = out[0];
    centre[2 * k + 1] = out[1];
    left[2 * k] = out[0] + half * nx;
    left[2 * k + 1] = out[1] + half * ny;
    right[2 * k] = out[0] - half * nx;
    right[2 * k + 1] = out[1] - half * ny;
    curvature[k] = len > 0 ? curvatureAtTime(data, t) : Number.NaN;
  }
  return { count: N, s, centre, left, right, curvature };
}
