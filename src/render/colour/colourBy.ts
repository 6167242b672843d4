// Colouring the loop by a quantity along it: speed |v| or signed curvature κ. The quantities come
// straight from the segment polynomials (not from the polyline, whose chords have no speed), and
// the colour range is one per contour, found once and cached, so that zooming or a new frame
// never shifts the colours.

import type { Contour, SpeedProfile } from "../../core/index.ts";
import { contourSegments, wrapModulo } from "../../core/internal.ts";
import { VIRIDIS_GRADIENT, VIRIDIS_STOP_COLOURS } from "./colourMap.ts";

/**
 * What colours the loop: nothing ("none"), its speed, its curvature, or the speed of its retimed
 * lap ("retimed": the profile set by setRetimedProfile; |v| while the loop has none).
 */
export type ColourBy = "none" | "speed" | "curvature" | "retimed";
export type ColourQuantity = Exclude<ColourBy, "none">;

export const COLOUR_BY_CHOICES: readonly ColourBy[] = Object.freeze(["none", "speed", "curvature"]);

/**
 * The values the colour map spans: min…max of speed; a symmetric −K…K of curvature, 0 in the
 * middle. K is max|κ| unless a few tight turns would squeeze the rest of the loop into the middle
 * colour (they do in most random loops: max|κ| is often a thousand times the median); then
 * `clipped`, K is the 95th percentile of |κ| by arc length (rounded up to 2 digits) and the turns
 * beyond it are drawn in the end colours.
 */
export interface ColourRange {
  readonly min: number;
  readonly max: number;
  /** Values beyond min…max occur, drawn in the end colours (a legend says ≤ min, ≥ max). */
  readonly clipped: boolean;
}

/**
 * The quantity at global time t from normalised coefficients (12 a segment, w = u / T), or NaN
 * for curvature where the speed is 0. No allocation: it runs once per polyline point.
 */
export function quantityAt(coef: Float64Array, n: number, T: number, t: number, by: ColourQuantity): number {
  const r = t / T;
  let i = Math.floor(r);
  if (i >= n) i = n - 1;
  else if (i < 0) i = 0;
  const w = r - i;
  const o = 12 * i;
  const dx = coef[o + 1] + w * (2 * coef[o + 2] + w * (3 * coef[o + 3] + w * (4 * coef[o + 4] + w * 5 * coef[o + 5])));
  const dy =
    coef[o + 7] + w * (2 * coef[o + 8] + w * (3 * coef[o + 9] + w * (4 * coef[o + 10] + w * 5 * coef[o + 11])));
  const s2 = dx * dx + dy * dy;
  if (by === "speed") return Math.sqrt(s2) / T;
  const ddx = 2 * coef[o + 2] + w * (6 * coef[o + 3] + w * (12 * coef[o + 4] + w * 20 * coef[o + 5]));
  const ddy = 2 * coef[o + 8] + w * (6 * coef[o + 9] + w * (12 * coef[o + 10] + w * 20 * coef[o + 11]));
  // In w rather than t: the powers of T cancel, and the same guard as the core's curvatureAt.
  const cube = s2 * Math.sqrt(s2);
  return cube > 1e-290 ? (dx * ddy - dy * ddx) / cube : NaN;
}

// A dense scan finds each extreme's neighbourhood and a golden-section search inside it the
// extreme itself, far below the legend's three digits, for a few hundred thousand evaluations
// even at n = 10 000 (core's contourStats is exact but takes about a second there). Every local
// extreme of the samples is refined, not only the best sample: a sharp dip of speed or peak of
// curvature (a near-stall) can fall between samples that are not the lowest or highest.
const SCAN_BUDGET = 1 << 16;
const GOLDEN = (Math.sqrt(5) - 1) / 2;
const SEARCH_STEPS = 48;
const CAP_PER_SEGMENT = 1024;

/**
 * `steps` of a golden-section search for the extreme (largest if `largest`) of f in [a, b], f
 * unimodal there: out[0], out[1] get the bracket left, out[2] the best value found.
 */
function goldenSearch(
  f: (t: number) => number,
  a: number,
  b: number,
  largest: boolean,
  steps: number,
  out: Float64Array,
): void {
  const sign = largest ? -1 : 1;
  let c = b - GOLDEN * (b - a),
    d = a + GOLDEN * (b - a);
  let fc = sign * f(c),
    fd = sign * f(d);
  for (let k = 0; k < steps; k++) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - GOLDEN * (b - a);
      fc = sign * f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + GOLDEN * (b - a);
      fd = sign * f(d);
    }
  }
  out[0] = a;
  out[1] = b;
  out[2] = sign * Math.min(fc, fd);
}

/** The smallest number of 2 significant digits ≥ x > 0. */
function roundUp2(x: number): number {
  const e = Math.floor(Math.log10(x)) - 1;
  const m = Math.ceil(x / 10 ** e - 1e-9);
  return e < 0 ? m / 10 ** -e : m * 10 ** e;
}

const OCTAVE_BINS = 16;
const HISTOGRAM_OCTAVES = 160; // 2^-80 … 2^80: every curvature a loop in range can have
const CLIP_QUANTILE = 0.95;

function computeRange(contour: Contour, by: ColourQuantity): ColourRange {
  const { coef, count: n, stepSize: T } = contourSegments(contour);
  const period = n * T;
  const perSegment = Math.min(CAP_PER_SEGMENT, Math.max(8, Math.floor(SCAN_BUDGET / n)));
  const h = T / perSegment;
  const total = n * perSegment;
  const speedAt = (t: number) => quantityAt(coef, n, T, wrapModulo(t, period), "speed");
  const f = by === "speed" ? speedAt : (t: number) => Math.abs(quantityAt(coef, n, T, wrapModulo(t, period), by));
  const samples = new Float64Array(total);
  // k·h < n·T: no wrapping needed here, only in the searches, which reach across t = 0.
  for (let k = 0; k < total; k++) {
    const v = quantityAt(coef, n, T, k * h, by);
    samples[k] = by === "speed" ? v : Math.abs(v);
  }
  let lo = Infinity,
    hi = -Infinity;
  for (let k = 0; k < total; k++) {
    const v = samples[k];
    if (v > hi) hi = v;
    if (v < lo) lo = v;
  }
  if (hi === -Infinity) return { min: 0, max: 0, clipped: false }; // κ nowhere defined: a loop at rest
  const found = new Float64Array(3);
  const refine = (k: number, largest: boolean): number => {
    goldenSearch(f, (k - 1) * h, (k + 1) * h, largest, SEARCH_STEPS, found);
    return found[2];
  };
  for (let k = 0; k < total; k++) {
    const v = samples[k];
    if (!(v === v)) continue; // NaN: curvature at a stall
    const left = samples[k === 0 ? total - 1 : k - 1],
      right = samples[k === total - 1 ? 0 : k + 1];
    // A V-shaped extreme through the three samples (the sharpest a near-stall makes of speed)
    // reaches |left − right| / 2 beyond the middle one; a smooth one less. A local extreme
    // further than that from the best cannot beat it: a long loop's thousands of bumps are skipped.
    const reach = 0.5 * Math.abs(left - right);
    // `>`, `<`: NaN neighbours (stalls) count as no obstacle, and a NaN result changes nothing.
    if (v + reach > hi && !(left > v) && !(right > v)) {
      const top = refine(k, true);
      if (top > hi) hi = top;
    }
    if (by === "speed" && v - reach < lo && !(left < v) && !(right < v)) {
      const bottom = refine(k, false);
      if (bottom < lo) lo = bottom;
    }
  }
  if (by === "speed") return { min: lo, max: hi, clipped: false };

  // The 95th percentile of |κ| by arc length, from a histogram in sixteenths of an octave.
  const bins = new Float64Array(OCTAVE_BINS * HISTOGRAM_OCTAVES);
  let length = 0;
  for (let k = 0; k < total; k++) {
    const v = samples[k];
    if (!(v > 0)) continue;
    const ds = quantityAt(coef, n, T, k * h, "speed") * h;
    const bin = Math.floor((Math.log2(v) + HISTOGRAM_OCTAVES / 2) * OCTAVE_BINS);
    bins[Math.max(0, Math.min(bins.length - 1, bin))] += ds;
    length += ds;
  }
  let quantile = 0;
  for (let b = 0, sum = 0; b < bins.length && length > 0; b++) {
    sum += bins[b];
    if (sum >= CLIP_QUANTILE * length) {
      quantile = 2 ** ((b + 1) / OCTAVE_BINS - HISTOGRAM_OCTAVES / 2);
      break;
    }
  }
  const limit = quantile > 0 ? roundUp2(quantile) : hi;
  return limit < hi ? { min: -limit, max: limit, clipped: true } : { min: -hi, max: hi, clipped: false };
}

const ranges = new WeakMap<Contour, Partial<Record<ColourQuantity, ColourRange>>>();
const retimed = new WeakMap<Contour, SpeedProfile>();
const retimedRanges = new WeakMap<SpeedProfile, ColourRange>();

/** The retimed lap that "retimed" colours `contour` by (null: none, coloured by |v|). */
export function setRetimedProfile(contour: Contour, profile: SpeedProfile | null): void {
  if (profile === null) retimed.delete(contour);
  else retimed.set(contour, profile);
}

/** The retimed lap set for `contour`, or null. */
export function retimedProfileOf(contour: Contour): SpeedProfile | null {
  return retimed.get(contour) ?? null;
}

/** The retimed speed at t (the profile's v at the arc length reached at t). */
export function retimedSpeedAt(contour: Contour, profile: SpeedProfile, t: number): number {
  return profile.speedAt(contour.lengthAt(t));
}

/** min…max of a retimed lap's speed, from a dense scan in s (its extremes are where phases meet). */
function retimedRange(profile: SpeedProfile): ColourRange {
  let range = retimedRanges.get(profile);
  if (range === undefined) {
    let lo = Infinity,
      hi = -Infinity;
    const count = 4096;
    for (let k = 0; k < count; k++) {
      const v = profile.speedAt((k / count) * profile.length);
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    range = Object.freeze({ min: lo, max: hi, clipped: false });
    retimedRanges.set(profile, range);
  }
  return range;
}

/**
 * The range the colour map spans for `contour` coloured `by` speed (the actual min…max of |v|
 * along the lap) or curvature (symmetric, ±max|κ|, so that a straight stretch is the middle
 * colour). Computed once per contour and cached: the app's legend and the painter share it.
 */
export function colourRange(contour: Contour, by: ColourQuantity): ColourRange {
  if (by === "retimed") {
    const profile = retimed.get(contour);
    return profile === undefined ? colourRange(contour, "speed") : retimedRange(profile);
  }
  let entry = ranges.get(contour);
  if (entry === undefined) ranges.set(contour, (entry = {}));
  return (entry[by] ??= Object.freeze(computeRange(contour, by)));
}

/** What a legend shows: plain data, turned into DOM by the app and the widget (as text only). */
export interface ColourLegend {
  readonly label: ColourQuantity;
  readonly unit: string;
  /** The ends of the range, to 3 significant digits. */
  readonly min: string;
  readonly max: string;
  /** The range is clipped (ColourRange.clipped): show the ends as ≤ min and ≥ max. */
  readonly clipped: boolean;
  /** The ends as a legend prints them: min and max, as "≤ min" and "≥ max" when clipped. */
  readonly ends: readonly [string, string];
  /** The map's stops as CSS colours, low to high. */
  readonly stops: readonly string[];
  /** The same as a CSS linear-gradient, left (min) to right (max). */
  readonly gradient: string;
}

/** `value` to 3 significant digits, with a true minus sign. */
export function formatValue(value: number): string {
  if (!Number.isFinite(value)) return Number.isNaN(value) ? "–" : value > 0 ? "∞" : "−∞";
  const text = String(Number(value.toPrecision(3)));
  return text.startsWith("-") ? `−${text.slice(1)}` : text;
}

// The gradient lives with the colour map (a stylesheet needs it without colour-by's figures).
export { VIRIDIS_GRADIENT } from "./colourMap.ts";

export function colourLegend(range: ColourRange, by: ColourQuantity): ColourLegend {
  return {
    label: by,
    unit: by === "speed" ? "units per time unit" : by === "retimed" ? "units per second" : "1 / unit",
    min: formatValue(range.min),
    max: formatValue(range.max),
    clipped: range.clipped,
    // Clipped: the tightest turns lie beyond the ends and show in the end colours.
    ends: range.clipped
      ? [`≤ ${formatValue(range.min)}`, `≥ ${formatValue(range.max)}`]
      : [formatValue(range.min), formatValue(range.max)],
    stops: VIRIDIS_STOP_COLOURS,
    gradient: VIRIDIS_GRADIENT,
  };
}
