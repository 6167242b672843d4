// One tile's loop as plain arrays: the contour flattened for the tile's pixel size, the times of
// its points (the tracing point walks them) and the random points. No DOM, so the tile worker
// computes the same thing as the page, and the result crosses postMessage without copying.

import { flattenContour, generate, type Box, type ContourParams } from "../core/index.ts";
import { deviceTransform, fitView, type Viewport } from "../render/index.ts";

export interface TileLine {
  /** x, y pairs of the closed polyline (the last point repeats the first). */
  readonly xy: Float64Array;
  /** Global time of each point, ascending from 0 to period. */
  readonly t: Float64Array;
  readonly count: number;
  /** x, y pairs of the random points (at most MAX_TILE_RANDOM_POINTS of them). */
  readonly random: Float64Array;
  readonly period: number;
  readonly bounds: Box;
}

/** Device pixels a tile's polyline may stray from the curve: finer would not show. */
const TOLERANCE_DEVICE_PX = 0.35;
const MAX_POINTS = 2_000_000;
/** A tile is small: more dots than this are one smudge. */
export const MAX_TILE_RANDOM_POINTS = 2_000;
/** Space around the loop inside its tile, as a fraction of the loop's box. */
export const TILE_MARGIN = 0.08;

export function tileLine(params: ContourParams, seed: string, viewport: Viewport): TileLine {
  const { contour, randomPoints } = generate(params, seed);
  const view = fitView(contour.bounds, viewport, TILE_MARGIN);
  let tolerance = TOLERANCE_DEVICE_PX / (view.scale * viewport.dpr);
  if (!(tolerance > 0 && Number.isFinite(tolerance))) tolerance = 1;
  let line;
  for (;;) {
    try {
      line = flattenContour(contour, tolerance, MAX_POINTS);
      break;
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
      tolerance *= 4; // a loop too dense for its tile: coarser is all the tile can show anyway
    }
  }
  const shown = Math.min(randomPoints.length, MAX_TILE_RANDOM_POINTS);
  const random = new Float64Array(2 * shown);
  for (let k = 0; k < shown; k++) {
    random[2 * k] = randomPoints[k].x;
    random[2 * k + 1] = randomPoints[k].y;
  }
  return {
    xy: line.xy,
    t: line.t,
    count: line.count,
    random,
    period: contour.period,
    bounds: { ...contour.bounds },
  };
}

/** The buffers behind a TileLine, for postMessage's transfer list. */
export function tileLineBuffers(line: TileLine): ArrayBuffer[] {
  return [line.xy.buffer, line.t.buffer, line.random.buffer] as ArrayBuffer[];
}

/** World → device pixels for a tile of `viewport`. */
export function tileTransform(line: TileLine, viewport: Viewport): [number, number, number, number] {
  return deviceTransform(fitView(line.bounds, viewport, TILE_MARGIN), viewport);
}

/**
 * The point at a fraction `u` ∈ [0, 1) of the lap's time, interpolated along the polyline,
 * into out[0], out[1] (world units). No allocation: it runs every frame of a hovered tile.
 */
export function pointAtFraction(line: TileLine, u: number, out: Float64Array): void {
  const { t, xy, count } = line;
  const time = u * line.period;
  let lo = 0;
  let hi = count - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  const span = t[hi] - t[lo];
  const f = span > 0 ? Math.min(1, Math.max(0, (time - t[lo]) / span)) : 0;
  out[0] = xy[2 * lo] + f * (xy[2 * hi] - xy[2 * lo]);
  out[1] = xy[2 * lo + 1] + f * (xy[2 * hi + 1] - xy[2 * lo + 1]);
}
