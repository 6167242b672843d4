// A Generated result prepared for drawing: typed arrays of the marks, typical speed and
// acceleration for arrow scaling, and the flattened polyline cached per zoom level (the
// flattening is the one expensive step, and a frame must never redo it).

import {
  flattenContour,
  naiveRandomPoints,
  type Contour,
  type ContourPoint,
  type Generated,
  type Polyline,
} from "../../core/index.ts";
import { changedSegments, reflatten } from "./reflatten.ts";
import type { SceneTrack } from "./trackScene.ts";

export interface ScenePolyline extends Polyline {
  /** The tolerance (world units) it was flattened to. */
  readonly tolerance: number;
  /** segmentStart[i]: index of the first polyline point of segment i; segmentStart[n] = count - 1. */
  readonly segmentStart: Int32Array;
}

export interface Scene {
  readonly generated: Generated;
  readonly contour: Contour;
  /** x, y pairs. */
  readonly via: Float64Array;
  readonly random: Float64Array;
  /** The same uniform numbers spent uniformly in t (computed on first use). */
  naive(): Float64Array;
  /** Mean speed over a lap (L / period) and mean |acceleration|: arrow lengths are relative to them. */
  readonly meanSpeed: number;
  readonly meanAcceleration: number;
  /** The polyline within about `tolerance` of the curve (never coarser than twice that). */
  polyline(tolerance: number): ScenePolyline;
  /** The polylines flattened so far, by tolerance exponent: what the next scene of an edit starts from. */
  polylines(): ReadonlyMap<number, ScenePolyline>;
  /** The loop as a track (trackScene.ts's prepareTrack): its edges and start/finish line are drawn too. */
  readonly track?: SceneTrack | null;
}

/** The exponent of the power-of-two tolerance a scene flattens `tolerance` to. */
export function toleranceExponent(tolerance: number): number {
  return Math.floor(Math.log2(Math.max(tolerance, 1e-12)));
}

/**
 * A tolerance far finer than a pixel column of any plot of x(t) or y(t): the plots' samples
 * (plots.ts), which depend on the loop alone, so that a worker can flatten them in advance.
 */
export function plotTolerance(contour: Contour): number {
  const b = contour.bounds;
  return Math.max(b.maxX - b.minX, b.maxY - b.minY, 1e-9) / 4000;
}

/**
 * The tolerances worth flattening before a large loop reaches the page (the generator worker
 * does): the plots' samples and one step coarser, which is what a view fitted to a window
 * about 1300 CSS pixels across asks for; a fitted view a little larger or smaller uses one of
 * them meanwhile (Scene.polyline).
 */
export function seedTolerances(contour: Contour): number[] {
  const e = toleranceExponent(plotTolerance(contour));
  return [2 ** e, 2 ** (e + 1)];
}

/** `contour` flattened for a scene to `tolerance` (a power of two); RangeError past the cap. */
export function scenePolyline(contour: Contour, tolerance: number): ScenePolyline {
  return withStarts(flattenContour(contour, tolerance, MAX_POLYLINE_POINTS), contour, tolerance);
}

function withStarts(line: Polyline, contour: Contour, tolerance: number): ScenePolyline {
  return { ...line, tolerance, segmentStart: segmentStarts(line, contour.viaPointCount, contour.stepSize) };
}

// A polyline much above this many points is not worth it: screens show no more detail.
const MAX_POLYLINE_POINTS = 3_000_000;
const CACHE_SIZE = 3;

function pairs(points: readonly ContourPoint[] | readonly { x: number; y: number }[]): Float64Array {
  const out = new Float64Array(points.length * 2);
  points.forEach((p, i) => {
    out[2 * i] = p.x;
    out[2 * i + 1] = p.y;
  });
  return out;
}

function segmentStarts(line: Polyline, n: number, T: number): Int32Array {
  const starts = new Int32Array(n + 1);
  let k = 0;
  for (let i = 0; i < n; i++) {
    const t0 = i * T;
    while (k < line.count - 1 && line.t[k] < t0) k++;
    starts[i] = k;
  }
  starts[n] = line.count - 1;
  return starts;
}

function meanAcceleration(contour: Contour): number {
  const samples = 256;
  let sum = 0;
  for (let k = 0; k < samples; k++) {
    const a = contour.accelerationAt(((k + 0.5) / samples) * contour.period);
    sum += Math.hypot(a.x, a.y);
  }
  return sum / samples;
}

/**
 * `generated` ready to draw. `previous`: the scene of the same loop before an edit; its
 * polylines are rebuilt segment by segment instead of flattened anew (reflatten.ts). `seeds`:
 * polylines of this very loop flattened elsewhere (scenePolyline in the generator worker); a
 * tolerance none of them has exactly is then served by a seed up to four times finer or two
 * times coarser (within the "never coarser than twice" promise) rather than by flattening the
 * whole loop on the page's thread. `track`: the loop's edges and start pose (prepareTrack), or none.
 */
export function prepareScene(
  generated: Generated,
  previous?: Scene,
  seeds: readonly ScenePolyline[] = [],
  track: SceneTrack | null = null,
): Scene {
  const { contour } = generated;
  const cache = new Map<number, ScenePolyline>();
  const seeded = new Map<number, ScenePolyline>();
  for (const seed of seeds) {
    const exponent = toleranceExponent(seed.tolerance);
    if (seed.tolerance !== 2 ** exponent || seed.segmentStart.length !== contour.viaPointCount + 1) continue;
    seeded.set(exponent, seed);
    cache.set(exponent, seed);
  }
  // Only the old polylines are kept, not the old scene: a drag must not chain every scene it made.
  const inherited = new Map(previous?.polylines() ?? []);
  const before = previous?.contour ?? null;
  let changed: Uint8Array | null | undefined;
  let naive: Float64Array | null = null;
  let acceleration: number | undefined;
  const b = contour.bounds;
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY);
  // Coarsest useful tolerance: below it the loop is a blob anyway; it also bounds the fallback.
  const coarsest = Math.max(size, 1e-9);

  const polyline = (tolerance: number): ScenePolyline => {
    // Powers of two: zooming by less than 2x reuses the polyline.
    let exponent = toleranceExponent(tolerance);
    for (;;) {
      const hit = cache.get(exponent);
      if (hit) {
        cache.delete(exponent);
        cache.set(exponent, hit); // most recently used last
        return hit;
      }
      const stand =
        seeded.get(exponent) ?? seeded.get(exponent - 1) ?? seeded.get(exponent + 1) ?? seeded.get(exponent - 2);
      if (stand) return stand;
      const tol = 2 ** exponent;
      const base = inherited.get(exponent);
      inherited.delete(exponent);
      if (base !== undefined && before !== null) changed ??= changedSegments(before, contour);
      const rebuilt =
        base !== undefined && changed ? reflatten(base, contour, tol, changed, MAX_POLYLINE_POINTS) : null;
      try {
        const line = rebuilt ?? flattenContour(contour, tol, MAX_POLYLINE_POINTS);
        const entry = withStarts(line, contour, tol);
        cache.set(exponent, entry);
        if (cache.size > CACHE_SIZE) cache.delete(cache.keys().next().value as number);
        return entry;
      } catch (error) {
        // Too many points at this zoom: accept a coarser line rather than no line.
        if (!(error instanceof RangeError) || tol > coarsest) throw error;
        exponent += 2;
      }
    }
  };

  return {
    generated,
    contour,
    via: pairs(contour.viaPoints),
    random: pairs(generated.randomPoints),
    naive() {
      naive ??= pairs(naiveRandomPoints(contour, generated.params.randPointCount, generated.seed));
      return naive;
    },
    meanSpeed: contour.period > 0 ? contour.length / contour.period : 0,
    // Only edit mode's handles ask; 256 evaluations are not worth a first frame's time.
    get meanAcceleration() {
      return (acceleration ??= meanAcceleration(contour));
    },
    polyline,
    polylines: () => cache,
    track,
  };
}

/** Index of the last polyline point with t ≤ time (binary search). */
export function indexAtTime(line: Polyline, time: number): number {
  let lo = 0;
  let hi = line.count - 1;
  if (time >= line.t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (line.t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}
