// Speed |v| and signed curvature over a lap, as plot series beside x(t) and y(t). Both come
// from one dense trajectory table per scene (core's sampleTrajectory, by time, which carries s
// too, so the same samples plot against t or against arc length).

import { sampleTrajectory, type Contour, type Trajectory } from "../../core/index.ts";
import type { PlotSeries, SeriesSamples } from "./plots.ts";
import type { Scene } from "../scene/scene.ts";
import { selectKth } from "./select.ts";

// Far more rows than pixel columns; more for long loops, where each segment still needs a few
// dozen, up to a cap that keeps one table to a few tens of milliseconds.
const MIN_ROWS = 8192;
const ROWS_PER_SEGMENT = 48;
const MAX_ROWS = 200_000;

const tables = new WeakMap<Scene, Trajectory>();

/** The dense table of a contour (what analysisTable keeps; the generator worker makes it too). */
export function sampleAnalysisTable(contour: Contour): Trajectory {
  const count = Math.min(MAX_ROWS, Math.max(MIN_ROWS, ROWS_PER_SEGMENT * contour.viaPointCount));
  return sampleTrajectory(contour, { count, by: "time" });
}

/** The scene's dense table, sampled once and kept with the scene. */
export function analysisTable(scene: Scene): Trajectory {
  let table = tables.get(scene);
  if (table === undefined) {
    table = sampleAnalysisTable(scene.contour);
    tables.set(scene, table);
  }
  return table;
}

/** `table`, sampleAnalysisTable of this scene's loop made elsewhere, is the scene's table. */
export function seedAnalysisTable(scene: Scene, table: Trajectory): void {
  if (table.by !== "time" || table.t.length !== table.count || table.speed.length !== table.count) return;
  tables.set(scene, Object.freeze(table));
}

/** Smallest and largest value of a column, NaN (no value) left out; 0, 0 when none has one. */
function finiteRange(values: Float64Array): { lo: number; hi: number } {
  let lo = Infinity,
    hi = -Infinity;
  for (let k = 0; k < values.length; k++) {
    const v = values[k];
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  return lo <= hi ? { lo, hi } : { lo: 0, hi: 0 };
}

const CLIP_QUANTILE = 0.98;
const CLIP_FACTOR = 1.25;

/** The q-quantile of |v| over the values that have one (NaN left out); 0 when none has. */
function quantileOfMagnitude(values: Float64Array, q: number): number {
  const magnitudes = new Float64Array(values.length);
  let count = 0;
  for (let k = 0; k < values.length; k++) if (!Number.isNaN(values[k])) magnitudes[count++] = Math.abs(values[k]);
  if (count === 0) return 0;
  return selectKth(magnitudes.subarray(0, count), Math.min(count - 1, Math.floor(q * count)));
}

function columnSamples(table: Trajectory, column: Float64Array): SeriesSamples {
  return { count: table.count, t: table.t, s: table.s, data: column, offset: 0, stride: 1 };
}

const speed: PlotSeries = {
  label: "speed |v|",
  colour: (theme) => theme.plotX,
  // From 0, so that a stall reads as one at a glance.
  range: (scene) => ({ lo: 0, hi: finiteRange(analysisTable(scene).speed).hi }),
  valueAt(scene, t) {
    const v = scene.contour.velocityAt(t);
    return Math.hypot(v.x, v.y);
  },
  samples: (scene) => columnSamples(analysisTable(scene), analysisTable(scene).speed),
};
export const SPEED_SERIES: PlotSeries = Object.freeze(speed);

const curvature: PlotSeries = {
  label: "curvature κ (signed, + turns left; spikes clipped)",
  colour: (theme) => theme.plotY,
  range(scene) {
    const values = analysisTable(scene).curvature;
    const { lo, hi } = finiteRange(values);
    // Near a stall |κ| grows without bound, and one spike would flatten the rest of the lap to
    // a line: the range stops a little past where 98% of the lap lies (the spike runs off the
    // plot, where it is clipped). Always including 0: the sign is the point of a signed plot.
    const reach = CLIP_FACTOR * quantileOfMagnitude(values, CLIP_QUANTILE);
    return { lo: Math.min(Math.max(lo, -reach), 0), hi: Math.max(Math.min(hi, reach), 0) };
  },
  valueAt: (scene, t) => scene.contour.curvatureAt(t) ?? NaN,
  samples: (scene) => columnSamples(analysisTable(scene), analysisTable(scene).curvature),
};
export const CURVATURE_SERIES: PlotSeries = Object.freeze(curvature);

/** Speed above curvature. */
export const ANALYSIS_SERIES: readonly PlotSeries[] = Object.freeze([SPEED_SERIES, CURVATURE_SERIES]);
