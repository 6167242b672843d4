// The nine generator parameters of docs/format.md, their ranges and defaults: the one place they live.
// The library, the URL reader, the panel and the widget all read these tables.

import { checkParamNames } from "./names.ts";
import { show } from "./show.ts";

/** The nine generator parameters of docs/format.md (the original design's names in PARAM_SPECS[k].seedName). */
export interface ContourParams {
  viaPointCount: number;
  randPointCount: number;
  stepSize: number;
  minX: number;
  maxX: number;
  minY: number;
  maxY: number;
  velThresh: number;
  accThresh: number;
}

/** The name of one parameter, e.g. "viaPointCount". */
export type ParamName = keyof ContourParams;

/** What one parameter is: its names, kind, range, default and a phrase for a label. */
export interface ParamSpec {
  readonly name: ParamName;
  /** URL key and widget attribute (docs/format.md). */
  readonly key: string;
  /** The constant of the original design (docs/format.md lists them), so that its readers recognise the knob. */
  readonly seedName: string;
  readonly integer: boolean;
  readonly min: number;
  readonly max: number;
  readonly default: number;
  readonly description: string;
}

/**
 * The ranges every reader enforces (docs/format.md's Parameters). Upper limits are ours (docs/format.md leaves
 * them to the project). They keep the app interactive: build cost grows with the via point count
 * only, never with the step size, and 10^5 random points still draw in one frame. T has a floor
 * because c5 grows like 1/T^5: much below 1e-3 the coefficients leave the range where double
 * arithmetic keeps docs/format.md's accuracy.
 */
export const LIMITS = /* @__PURE__ */ Object.freeze({
  maxViaPoints: 10_000,
  maxRandPoints: 100_000,
  minStepSize: 0.001,
  maxStepSize: 10_000,
  maxCoordinate: 1_000_000,
  maxThreshold: 100_000,
  /** Largest |value| of a via point's position, velocity or acceleration in buildContour. */
  maxViaMagnitude: 1e9,
  /** Largest |value| in via points set by hand (docs/format.md's `via` key, generate's viaPoints). */
  maxViaValue: 1_000_000,
  /** Most via points a share link carries (docs/format.md: a URL holds 1–1 000 tuples). */
  maxLinkViaPoints: 1_000,
  minSeedLength: 1,
  maxSeedLength: 64,
} as const);

const C = LIMITS.maxCoordinate;

/** An array frozen with each of its elements (one level: the tables' rows are flat). */
function freezeAll<T extends object>(rows: T[]): readonly Readonly<T>[] {
  for (const row of rows) Object.freeze(row);
  return Object.freeze(rows);
}

/**
 * Every parameter, in docs/format.md's order (the order of a share link's keys). Frozen, as are
 * all the exported tables: every reader in the process relies on them, so none may change them.
 */
export const PARAM_SPECS: readonly ParamSpec[] = /* @__PURE__ */ freezeAll([
  {
    name: "viaPointCount",
    key: "n",
    seedName: "VIA_POINT_COUNT",
    integer: true,
    min: 1,
    max: LIMITS.maxViaPoints,
    default: 5,
    description: "via points the contour visits",
  },
  {
    name: "randPointCount",
    key: "r",
    seedName: "RAND_POINT_COUNT",
    integer: true,
    min: 0,
    max: LIMITS.maxRandPoints,
    default: 2,
    description: "random points drawn on the contour",
  },
  {
    name: "stepSize",
    key: "T",
    seedName: "STEP_SIZE",
    integer: false,
    min: LIMITS.minStepSize,
    max: LIMITS.maxStepSize,
    default: 10,
    description: "time from one via point to the next",
  },
  {
    name: "minX",
    key: "x0",
    seedName: "MIN_X_POS",
    integer: true,
    min: -C,
    max: C,
    default: 0,
    description: "smallest via point x",
  },
  {
    name: "maxX",
    key: "x1",
    seedName: "MAX_X_POS",
    integer: true,
    min: -C,
    max: C,
    default: 800,
    description: "largest via point x",
  },
  {
    name: "minY",
    key: "y0",
    seedName: "MIN_Y_POS",
    integer: true,
    min: -C,
    max: C,
    default: 0,
    description: "smallest via point y",
  },
  {
    name: "maxY",
    key: "y1",
    seedName: "MAX_Y_POS",
    integer: true,
    min: -C,
    max: C,
    default: 600,
    description: "largest via point y",
  },
  {
    name: "velThresh",
    key: "v",
    seedName: "VEL_THRESH",
    integer: true,
    min: 0,
    max: LIMITS.maxThreshold,
    default: 500,
    description: "via velocities drawn in [-v, v]",
  },
  {
    name: "accThresh",
    key: "a",
    seedName: "ACC_THRESH",
    integer: true,
    min: 0,
    max: LIMITS.maxThreshold,
    default: 100,
    description: "via accelerations drawn in [-a, a]",
  },
]);

/** PARAM_SPECS by name (frozen). */
export const PARAM_SPEC: Readonly<Record<ParamName, ParamSpec>> = /* @__PURE__ */ Object.freeze(
  Object.fromEntries(PARAM_SPECS.map((spec) => [spec.name, spec])) as Record<ParamName, ParamSpec>,
);

/** The original design's values (docs/format.md): what a link without a key means (frozen). */
export const DEFAULT_PARAMS: Readonly<ContourParams> = /* @__PURE__ */ Object.freeze(
  Object.fromEntries(PARAM_SPECS.map((spec) => [spec.name, spec.default])) as unknown as ContourParams,
);

/** The pairs that must be ordered, with the names a message uses for them (frozen). */
export const ORDERED_PAIRS: readonly (readonly [ParamName, ParamName])[] = /* @__PURE__ */ freezeAll([
  ["minX", "maxX"],
  ["minY", "maxY"],
]);

/**
 * The allowed values in words, for labels and messages.
 * @param spec - one of PARAM_SPECS
 * @returns e.g. "a whole number from 1 to 10000"
 */
export function describeRange(spec: ParamSpec): string {
  const kind = spec.integer ? "a whole number" : "a number";
  return `${kind} from ${spec.min} to ${spec.max}`;
}

/** Why `value` is not allowed for `spec`, or null when it is. */
export function paramProblem(spec: ParamSpec, value: unknown): string | null {
  if (typeof value !== "number" || !Number.isFinite(value)) {
    return `${spec.name} must be ${describeRange(spec)}, got ${show(value)}`;
  }
  if (spec.integer && !Number.isInteger(value)) {
    return `${spec.name} must be ${describeRange(spec)}, got ${value} (not whole)`;
  }
  if (value < spec.min || value > spec.max) {
    return `${spec.name} must be ${describeRange(spec)}, got ${value}`;
  }
  return null;
}

/** The nearest allowed value to a finite number: rounded if whole numbers are wanted, then clamped. */
export function nearestAllowed(spec: ParamSpec, value: number): number {
  const v = Math.min(spec.max, Math.max(spec.min, spec.integer ? Math.round(value) : value));
  return v === 0 ? 0 : v; // no −0 from Math.round(−0.4): it would not survive a round trip
}

/**
 * Complete and check parameters for the library: missing fields take their defaults; a field
 * that is no parameter's name throws a TypeError naming it and the parameter it most likely means
 * ("unknown parameter n; did you mean viaPointCount (n in a link)?"); a bad value throws a
 * TypeError or RangeError naming the field, the value and the allowed range.
 * @param params - any subset of the parameters, by their names (viaPointCount, not n)
 * @returns all nine, a new object
 * @throws TypeError or RangeError naming the field
 * @example
 * resolveParams({ viaPointCount: 7 }).stepSize; // 10, the default
 * resolveParams({ n: 7 }); // TypeError: unknown parameter n; did you mean viaPointCount (n in a link)?
 */
export function resolveParams(params: Partial<ContourParams> = {}): ContourParams {
  if (params === null || typeof params !== "object" || Array.isArray(params)) {
    throw new TypeError(`params must be an object of contour parameters, got ${show(params)}`);
  }
  checkParamNames(params, PARAM_SPECS);
  const out = { ...DEFAULT_PARAMS } as ContourParams;
  for (const spec of PARAM_SPECS) {
    const value = (params as Record<string, unknown>)[spec.name];
    if (value === undefined) continue;
    const problem = paramProblem(spec, value);
    if (problem !== null) {
      throw typeof value === "number" ? new RangeError(problem) : new TypeError(problem);
    }
    out[spec.name] = value as number;
  }
  for (const [lo, hi] of ORDERED_PAIRS) {
    if (out[lo] > out[hi]) {
      throw new RangeError(`${lo} must not exceed ${hi}, got ${lo} = ${out[lo]} and ${hi} = ${out[hi]}`);
    }
  }
  return out;
}

/** A UTF-16 surrogate without its partner: no URL can carry it, so no share link could. */
const LONE_SURROGATE = /[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/;

/**
 * Why `seed` cannot be a seed, or null when it can: 1 to 64 characters (code points), no half
 * of a surrogate pair.
 * @param seed - anything
 * @returns a sentence naming the problem, or null
 */
export function seedProblem(seed: unknown): string | null {
  if (typeof seed !== "string")
    return `seed must be a string of ${LIMITS.minSeedLength} to ${LIMITS.maxSeedLength} characters, got ${show(seed)}`;
  if (LONE_SURROGATE.test(seed))
    return "seed must be well-formed text (it holds half of a surrogate pair, which a link cannot carry)";
  const length = [...seed].length;
  if (length < LIMITS.minSeedLength || length > LIMITS.maxSeedLength) {
    return `seed must be ${LIMITS.minSeedLength} to ${LIMITS.maxSeedLength} characters long, got ${length}`;
  }
  return null;
}

/**
 * The seed, if it can be one (see seedProblem); otherwise a TypeError or RangeError.
 * @param seed - anything
 * @returns seed, unchanged
 */
export function checkSeed(seed: unknown): string {
  const problem = seedProblem(seed);
  if (problem !== null) throw typeof seed === "string" ? new RangeError(problem) : new TypeError(problem);
  return seed as string;
}
