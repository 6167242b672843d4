// One tile's loop as plain arrays: the contour flattened for the tile's pixel size, the times of
// its points (the tracing point walks them) and the random points. No DOM, so the tile worker
// computes the same thing as the page, and the result crosses postMessage without copying.

import {
  flattenContour,
  generate,
  generateTrack,
  type Box,
  type ContourParams,
  type Generated,
} from "../core/index.ts";
import type { TrackKeys } from "../core/internal.ts";
import { deviceTransform, fitView, prepareTrack, type SceneTrack, type Viewport } from "../render/index.ts";

/** A track the seed has none of (the format's sentence): the tile says "no track". */
export class NoTrackError extends Error {}

export interface TileLine {
  /** x, y pairs of the closed polyline (the last point repeats the first). */
  readonly xy: Float64Array;
  /** Global time of each point, ascending from 0 to period. */
  readonly t: Float64Array;
  readonly count: number;
  /** x, y pairs of the random points (at most MAX_TILE_RANDOM_POINTS of them). */
  readonly random: Float64Array;
  readonly period: number;
  /** What the tile frames: the loop's box, grown by half the width for a track. */
  readonly bounds: Box;
  /** Present for a track: its edges and start pose, as the renderer draws them (render's prepareTrack). */
  readonly track?: SceneTrack;
}

/** Device pixels a tile's polyline may stray from the curve: finer would not show. */
const TOLERANCE_DEVICE_PX = 0.35;
const MAX_POINTS = 2_000_000;
/** A tile is small: more dots than this are one smudge. */
export const MAX_TILE_RANDOM_POINTS = 2_000;
/** Space around the loop inside its tile, as a fraction of the loop's box. */
export const TILE_MARGIN = 0.08;

/** Edge samples per device pixel of the loop's length in a tile (one every 1.5 px), and their limits. */
const EDGE_SAMPLES_PER_PX = 1 / 1.5;
const MIN_EDGE_SAMPLES = 256;
const MAX_EDGE_SAMPLES = 8192;

/** The seed's loop, or its track when `track` is set (NoTrackError when the seed has none). */
function generateTile(params: ContourParams, seed: string, track: TrackKeys | null): Generated {
  if (track === null) return generate(params, seed);
  try {
    return generateTrack(params, seed, track);
  } catch (error) {
    if (error instanceof RangeError && error.message.startsWith("no valid track"))
      throw new NoTrackError(error.message);
    throw error;
  }
}

/** The track prepared for drawing, its edges sampled about every 1.5 device pixels of the tile. */
function tileTrack(generated: Generated, track: TrackKeys, pxPerUnit: number): SceneTrack {
  const length = generated.contour.length;
  const count = Math.min(
    MAX_EDGE_SAMPLES,
    Math.max(MIN_EDGE_SAMPLES, Math.ceil(length * pxPerUnit * EDGE_SAMPLES_PER_PX)),
  );
  return prepareTrack(generated, track, count);
}

function grown(box: Box, by: number): Box {
  return { minX: box.minX - by, minY: box.minY - by, maxX: box.maxX + by, maxY: box.maxY + by };
}

/**
 * One tile's picture of the seed's loop (or track, with `track`), for a tile of `viewport`.
 * @throws NoTrackError when the seed has no valid track (the format's sentence), or the core's errors
 */
export function tileLine(
  params: ContourParams,
  seed: string,
  viewport: Viewport,
  track: TrackKeys | null = null,
): TileLine {
  const generated = generateTile(params, seed, track);
  const { contour, randomPoints } = generated;
  const bounds = track === null ? { ...contour.bounds } : grown(contour.bounds, 0.5 * track.width);
  const view = fitView(bounds, viewport, TILE_MARGIN);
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
    bounds,
    ...(track === null ? {} : { track: tileTrack(generated, track, view.scale * viewport.dpr) }),
  };
}

/** The buffers behind a TileLine, for postMessage's transfer list. */
export function tileLineBuffers(line: TileLine): ArrayBuffer[] {
  const buffers = [line.xy.buffer, line.t.buffer, line.random.buffer];
  const edges = line.track?.edges;
  if (edges !== undefined) {
    buffers.push(edges.s.buffer, edges.centre.buffer, edges.left.buffer, edges.right.buffer, edges.curvature.buffer);
    buffers.push(line.track!.failing.buffer);
  }
  return buffers as ArrayBuffer[];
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
