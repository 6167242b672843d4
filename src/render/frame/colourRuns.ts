// A polyline drawn in the colours of a quantity along it. Each piece (point k to k + 1) takes the
// bucket of its mean value; consecutive pieces of one bucket form a run, and the runs are grouped
// by bucket, so that a whole loop, or any stretch of it, is at most COLOUR_BUCKETS strokes:
// one path per colour, as colourSegments does, never one stroke per sample. Computed once per
// polyline (a scene's polyline is one zoom level of one contour) and cached with it.

import type { SpeedProfile } from "../../core/index.ts";
import { contourSegments } from "../../core/internal.ts";
import {
  colourRange,
  quantityAt,
  retimedProfileOf,
  retimedSpeedAt,
  type ColourQuantity,
  type ColourRange,
} from "../colour/colourBy.ts";
import { BUCKET_COLOURS, COLOUR_BUCKETS, bucketOf } from "../colour/colourMap.ts";
import type { Scene, ScenePolyline } from "../scene/scene.ts";
import { tracePolyline, type DirtyBox } from "./polylinePath.ts";
import type { ColourStroke, Surface } from "./layer.ts";

export interface ColourRuns {
  readonly range: ColourRange;
  /** pieceBucket[k]: the bucket of the piece from point k to k + 1. */
  readonly pieceBucket: Uint8Array;
  /** Runs of bucket b are runFrom/runTo[bucketStart[b] … bucketStart[b + 1] − 1], by position. */
  readonly bucketStart: Int32Array;
  /** First and last polyline point of each run. */
  readonly runFrom: Int32Array;
  readonly runTo: Int32Array;
  /** The retimed lap the runs were coloured by ("retimed"), else null. */
  readonly profile: SpeedProfile | null;
}

function buildRuns(scene: Scene, line: ScenePolyline, by: ColourQuantity): ColourRuns {
  const range = colourRange(scene.contour, by);
  const { coef, count: n, stepSize: T } = contourSegments(scene.contour);
  const profile = by === "retimed" ? retimedProfileOf(scene.contour) : null;
  const own = by === "retimed" ? "speed" : by;
  const valueAt = (t: number) =>
    profile !== null ? retimedSpeedAt(scene.contour, profile, t) : quantityAt(coef, n, T, t, own);
  const pieces = Math.max(0, line.count - 1);
  const pieceBucket = new Uint8Array(pieces);
  const perBucket = new Int32Array(COLOUR_BUCKETS + 1);
  let before = valueAt(line.t[0]);
  let runs = 0;
  for (let k = 0; k < pieces; k++) {
    const after = valueAt(line.t[k + 1]);
    // A stall (NaN curvature) at one end: the other end's value.
    const mean = Number.isNaN(before) ? after : Number.isNaN(after) ? before : 0.5 * (before + after);
    const b = bucketOf(mean, range.min, range.max);
    pieceBucket[k] = b;
    if (k === 0 || pieceBucket[k - 1] !== b) {
      perBucket[b + 1]++;
      runs++;
    }
    before = after;
  }
  for (let b = 0; b < COLOUR_BUCKETS; b++) perBucket[b + 1] += perBucket[b];
  const bucketStart = perBucket.slice();
  const next = perBucket; // reused as each bucket's fill position
  const runFrom = new Int32Array(runs),
    runTo = new Int32Array(runs);
  for (let k = 0; k < pieces;) {
    const b = pieceBucket[k];
    let end = k + 1;
    while (end < pieces && pieceBucket[end] === b) end++;
    const r = next[b]++;
    runFrom[r] = k;
    runTo[r] = end;
    k = end;
  }
  return { range, pieceBucket, bucketStart, runFrom, runTo, profile };
}

const cache = new WeakMap<ScenePolyline, Partial<Record<ColourQuantity, ColourRuns>>>();

/** The runs of `line` (one of `scene`'s polylines) coloured by `by`: built on first use, then cached. */
export function colourRuns(scene: Scene, line: ScenePolyline, by: ColourQuantity): ColourRuns {
  let entry = cache.get(line);
  if (entry === undefined) cache.set(line, (entry = {}));
  const runs = entry[by];
  // Retimed colours follow the profile set for the contour: another profile, new runs.
  if (runs !== undefined && (by !== "retimed" || runs.profile === retimedProfileOf(scene.contour))) return runs;
  return (entry[by] = buildRuns(scene, line, by));
}

/** The colour of the piece leaving point `index` (the last piece's at the end). */
export function colourAtIndex(scene: Scene, line: ScenePolyline, by: ColourQuantity, index: number): string {
  const { pieceBucket } = colourRuns(scene, line, by);
  if (pieceBucket.length === 0) return BUCKET_COLOURS[COLOUR_BUCKETS >> 1];
  return BUCKET_COLOURS[pieceBucket[Math.max(0, Math.min(pieceBucket.length - 1, index))]];
}

/** Points from..to of `line`, one stroke per colour that occurs there; `box` grows to cover them. */
export function strokeColoured(
  s: Surface,
  scene: Scene,
  line: ScenePolyline,
  from: number,
  to: number,
  by: ColourQuantity,
  box?: DirtyBox,
): void {
  if (to <= from) return;
  const { ctx } = s;
  const { bucketStart, runFrom, runTo } = colourRuns(scene, line, by);
  for (let b = 0; b < COLOUR_BUCKETS; b++) {
    const end = bucketStart[b + 1];
    // The first run of this bucket that ends after `from` (runs of a bucket are in order).
    let lo = bucketStart[b],
      hi = end;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (runTo[mid] <= from) lo = mid + 1;
      else hi = mid;
    }
    if (lo >= end || runFrom[lo] >= to) continue;
    ctx.strokeStyle = BUCKET_COLOURS[b];
    ctx.beginPath();
    for (let r = lo; r < end && runFrom[r] < to; r++) {
      tracePolyline(
        ctx,
        line.xy,
        Math.max(from, runFrom[r]),
        Math.min(to, runTo[r]),
        s.toDevice,
        s.width,
        s.height,
        box,
      );
    }
    ctx.stroke();
  }
}

/** Colour-by's painter step (layer.ts's Surface.colour): the painter draws plain without it. */
export const COLOUR_STEPS: ColourStroke = { stroke: strokeColoured, at: colourAtIndex };
