// The share URL codec of docs/format.md: the query string holds the seed always and every parameter
// that differs from its default. Reading never throws: whatever arrives, it returns a valid
// state and says, in words, what it corrected or ignored.

import { isDecimal } from "../params/decimal.ts";
import { FORMAT_VERSION } from "../build/generate.ts";
import { checkHandViaPoints } from "../build/handViaPoints.ts";
import {
  DEFAULT_PARAMS,
  LIMITS,
  ORDERED_PAIRS,
  PARAM_SPECS,
  PARAM_SPEC,
  describeRange,
  nearestAllowed,
  checkSeed,
  resolveParams,
  type ContourParams,
  type ParamSpec,
} from "../params/params.ts";
import { unknownParamMessage } from "../params/names.ts";
import { show } from "../params/show.ts";
import type { ViaPoint } from "../spline/segments.ts";
import type { RetimeLimits } from "../retime/limits.ts";
import { isRetimeKey, readRetimeQuery, writeRetimeQuery } from "./retimeQuery.ts";
import { VIA_KEY, readViaInto, writeVia } from "./viaQuery.ts";
import { isTrackKey, readTrackQuery, writeTrackQuery, type TrackKeys } from "./trackQuery.ts";

/** The share link's key of the seed. */
export const SEED_KEY = "seed";
/** The share link's key of the format version (absent means 1). */
export const FORMAT_KEY = "fv";
const MAX_PROBLEMS = 12;

/** What a share link says, corrected where it had to be. */
export interface ParsedQuery {
  params: ContourParams;
  /** null when the query holds no usable seed: the caller draws a fresh one. */
  seed: string | null;
  formatVersion: number;
  /**
   * The via points set by hand (docs/format.md's `via`; params.viaPointCount is then their count), or
   * null when the query has none or they were ignored: the contour is the seed's draw.
   */
  viaPoints: ViaPoint[] | null;
  /**
   * The retiming limits (docs/format.md's `vmax`, `alat`, `along`, `adec`, `grip`), or null when the
   * link has no valid vmax: the loop keeps its own timing.
   */
  retime: RetimeLimits | null;
  /**
   * The track's keys (the format's `track`, `gap`, `kmax`), or null when the link has no valid track:
   * the loop is the seed's ordinary draw (or its via points).
   */
  track: TrackKeys | null;
  /** One sentence for each key corrected or ignored. */
  problems: string[];
}

/**
 * The share link's query: the seed first, then the parameters that differ from the defaults,
 * in docs/format.md's order, then the via points when they were set by hand (docs/format.md's `via`, last:
 * n is then their count, and each number the shortest decimal that reads back to the same
 * double, −0 written "-0").
 *
 * @param params - any subset of the parameters
 * @param seed - 1 to 64 characters
 * @param viaPoints - optional: 1 to 1 000 via points set by hand (a link holds no more), each
 *   value finite and within ±1e6; null or absent: the seed's draw
 * @param extras - optional: `retime`, the limits of a retimed lap (docs/format.md's Retiming keys,
 *   written after the parameters and before `via`; null or absent: none) and `track`, a track's
 *   keys (the format's `track`, `gap`, `kmax`, written after the parameters; null or absent: not a track)
 * @returns the query, without "?"
 * @throws TypeError or RangeError naming the parameter, the value and the allowed range
 * @example
 * toQuery({ viaPointCount: 7 }, "misty-heron-42"); // "seed=misty-heron-42&n=7"
 * toQuery({}, "s", [{ x: 0, y: 0, vx: 1, vy: 0, ax: 0, ay: 0.5 }]); // "seed=s&n=1&via=0,0,1,0,0,0.5"
 * toQuery({}, "s", null, { retime: { vmax: 30, alat: 9.81 } }); // "seed=s&vmax=30&alat=9.81"
 * toQuery({ viaPointCount: 8 }, "s", null, { track: { width: 20, gap: 10 } }); // "seed=s&n=8&track=20&gap=10"
 */
export function toQuery(
  params: Partial<ContourParams>,
  seed: string,
  viaPoints?: readonly ViaPoint[] | null,
  extras?: { retime?: RetimeLimits | null; track?: TrackKeys | null },
): string {
  const p = resolveParams(params);
  checkSeed(seed);
  const edited = viaPoints !== undefined && viaPoints !== null;
  if (edited) {
    const max = LIMITS.maxLinkViaPoints;
    const why = ` for a share link (docs/format.md: a link holds at most ${max}; a JSON export holds up to ${LIMITS.maxViaPoints})`;
    checkHandViaPoints(viaPoints, "viaPoints", max, why);
    p.viaPointCount = viaPoints.length;
  }
  const retime = writeRetimeQuery(extras?.retime);
  const track = writeTrackQuery(extras?.track);
  const rest = [paramsQuery(p), track, retime].filter((part) => part !== "").join("&");
  const out = `${new URLSearchParams({ [SEED_KEY]: seed }).toString()}${rest === "" ? "" : `&${rest}`}`;
  // Written by hand, not through URLSearchParams: docs/format.md lets `,` and `;` stay unescaped, and its
  // digits, ".", "-" and "e" need no escaping either (no "+": |v| ≤ 1e6 never takes "e+").
  return edited ? `${out}&${VIA_KEY}=${writeVia(viaPoints)}` : out;
}

/**
 * The parameters alone, as a link writes them (no seed, no via points; "" at the defaults): for
 * links that stand for many loops, such as the gallery's.
 */
export function paramsQuery(params: Partial<ContourParams>): string {
  const p = resolveParams(params);
  const out = new URLSearchParams();
  for (const spec of PARAM_SPECS) {
    if (p[spec.name] !== DEFAULT_PARAMS[spec.name]) out.set(spec.key, String(p[spec.name]));
  }
  return out.toString();
}

/** Plain decimal notation, as the URL reader accepts it (no hex, no "Infinity", no blanks). */
export function isDecimalNumber(text: string): boolean {
  return isDecimal(text.trim());
}

/** Parse one parameter's text, or explain why it is replaced. */
function readNumber(spec: ParamSpec, text: string): { value: number; problem?: string } {
  const key = spec.key;
  const fallback = spec.default;
  const allowed = `allowed: ${describeRange(spec)}`;
  const trimmed = text.trim();
  if (trimmed === "") return { value: fallback, problem: `${key} is empty; using ${fallback} (${allowed})` };
  if (!isDecimal(trimmed))
    return { value: fallback, problem: `${key}=${show(text)} is not a number; using ${fallback} (${allowed})` };
  const raw = Number(trimmed);
  const value = nearestAllowed(spec, raw);
  if (value !== raw) {
    const why = !Number.isFinite(raw) || raw < spec.min || raw > spec.max ? "is out of range" : "is not a whole number";
    return { value, problem: `${key}=${show(trimmed)} ${why}; using ${value} (${allowed})` };
  }
  return { value };
}

/** A seed cut to its first 64 characters (code points), with a sentence when it had to be. */
export function truncateSeed(seed: string): { seed: string; problem?: string } {
  const cut = [...seed].slice(0, LIMITS.maxSeedLength).join("");
  if (cut === seed) return { seed };
  return {
    seed: cut,
    problem: `seed is longer than ${LIMITS.maxSeedLength} characters; using its first ${LIMITS.maxSeedLength}`,
  };
}

/** Swaps each min/max pair that arrived the wrong way round, saying so. */
export function orderPairs(params: ContourParams, problems: string[]): void {
  for (const [lo, hi] of ORDERED_PAIRS) {
    if (params[lo] > params[hi]) {
      problems.push(`${PARAM_SPEC[lo].key}=${params[lo]} is above ${PARAM_SPEC[hi].key}=${params[hi]}; swapped them`);
      [params[lo], params[hi]] = [params[hi], params[lo]];
    }
  }
}

/** A scheme ("https:", "file:", …): the text is an absolute URL. */
const SCHEME = /^[a-z][a-z\d+.-]*:/i;

/** A query without its fragment: a raw "#" ends it (a link writes a seed's "#" as %23). */
function withoutFragment(query: string): string {
  const hash = query.indexOf("#");
  return hash === -1 ? query : query.slice(0, hash);
}

function absoluteURL(text: string): URL | null {
  try {
    return new URL(text);
  } catch {
    return null;
  }
}

/**
 * The query of a share link however it comes: a whole URL ("https://example.org/loops/?seed=…"),
 * a relative one ("embed.html?seed=…"), "?seed=…", a bare "seed=…", or the hash form "#seed=…"
 * (also "#?seed=…", and a URL whose query is empty but whose hash holds the keys). A bare query's
 * first key comes before any "?" or "#", with its "="; a URL's path has none before its "?".
 */
export function linkQuery(link: string): string {
  const text = link.trim();
  // No bare query starts with a scheme (its first key is a word followed by "=").
  const url = SCHEME.test(text) ? absoluteURL(text) : null;
  if (url !== null) return url.search !== "" ? url.search.slice(1) : url.hash.slice(1).replace(/^\?/, "");
  if (text.startsWith("#")) return text.slice(1).replace(/^\?/, "");
  if (text.startsWith("?")) return withoutFragment(text.slice(1));
  const mark = text.indexOf("?");
  const hash = text.indexOf("#");
  const end = Math.min(mark === -1 ? text.length : mark, hash === -1 ? text.length : hash);
  const head = text.slice(0, end);
  // No "?" or "#", or a key before them: a bare query.
  if (end === text.length || /[=&]/.test(head)) return withoutFragment(text);
  const query = mark !== -1 && (hash === -1 || mark < hash) ? withoutFragment(text.slice(mark + 1)) : "";
  if (query !== "" || hash === -1) return query;
  return text.slice(hash + 1).replace(/^\?/, "");
}

/**
 * Reads a share link. Never throws: whatever arrives, it returns a valid state and says, in one
 * sentence each, what it corrected or ignored.
 *
 * @param query - the link as it comes: a whole URL, a relative one, "?seed=…", a bare query,
 *   the hash form "#seed=…", or its URLSearchParams
 * @returns the parameters, the seed (null when there is none to use) and the problems
 * @example
 * const { params, seed, problems } = parseQuery(location.href);
 * const result = generate(params, seed ?? randomSeedWord());
 * parseQuery("https://example.org/loops/?seed=misty-heron-42&n=7").seed; // "misty-heron-42"
 */
export function parseQuery(query: string | URLSearchParams): ParsedQuery {
  const problems: string[] = [];
  const params = { ...DEFAULT_PARAMS } as ContourParams;
  let seed: string | null = null;
  let search: URLSearchParams;
  try {
    if (typeof query === "string") search = new URLSearchParams(linkQuery(query));
    else if (query instanceof URLSearchParams) search = query;
    else throw new TypeError("not a query");
  } catch {
    search = new URLSearchParams();
    problems.push("the link's query could not be read; using the defaults");
  }

  const seen = new Map<string, number>();
  const retimeTexts = new Map<string, string>();
  const trackTexts = new Map<string, string>();
  let viaText: string | null = null;
  let countKey: number | null = null;
  for (const [key, value] of search) {
    const times = (seen.get(key) ?? 0) + 1;
    seen.set(key, times);
    if (times > 1) {
      if (times === 2) problems.push(`${show(key)} is given more than once; using the first`);
      continue;
    }
    if (key === SEED_KEY) {
      if (value === "") problems.push("seed is empty; using a new random seed");
      else {
        const cut = truncateSeed(value);
        seed = cut.seed;
        if (cut.problem !== undefined) problems.push(cut.problem);
      }
      continue;
    }
    if (key === FORMAT_KEY) {
      if (value.trim() !== String(FORMAT_VERSION)) {
        problems.push(
          `format version fv=${show(value)} is not one this release knows; reading the link as version ${FORMAT_VERSION}`,
        );
      }
      continue;
    }
    if (key === VIA_KEY) {
      viaText = value;
      continue;
    }
    if (isRetimeKey(key)) {
      retimeTexts.set(key, value);
      continue;
    }
    if (isTrackKey(key)) {
      trackTexts.set(key, value);
      continue;
    }
    const spec = PARAM_SPECS.find((s) => s.key === key);
    if (spec === undefined) {
      problems.push(`unknown key ${show(key)} ignored`);
      continue;
    }
    const read = readNumber(spec, value);
    params[spec.name] = read.value;
    if (spec.name === "viaPointCount") countKey = read.value;
    if (read.problem !== undefined) problems.push(read.problem);
  }

  orderPairs(params, problems);
  const viaPoints = viaText === null ? null : readViaInto(viaText, params, countKey, problems);
  const retime = readRetimeQuery(retimeTexts, problems);
  const track = readTrackQuery(trackTexts, params, viaPoints !== null, problems);

  if (problems.length > MAX_PROBLEMS) {
    const more = problems.length - (MAX_PROBLEMS - 1);
    problems.splice(MAX_PROBLEMS - 1, problems.length, `and ${more} more problems`);
  }
  return { params, seed, formatVersion: FORMAT_VERSION, viaPoints, retime, track, problems };
}

/**
 * The nearest valid value for one parameter from anything a user typed (panel, widget
 * attribute), with a sentence when it had to change. Shares parseQuery's rules.
 * @param name - the parameter
 * @param input - a number or the text typed
 * @returns the value to use, and the sentence if it is not what was typed
 */
export function correctParam(name: keyof ContourParams, input: unknown): { value: number; problem?: string } {
  const spec = typeof name === "string" && Object.hasOwn(PARAM_SPEC, name) ? PARAM_SPEC[name] : undefined;
  if (spec === undefined) {
    if (typeof name !== "string")
      throw new TypeError(`name must be a parameter's name such as "viaPointCount", got ${show(name)}`);
    throw new TypeError(unknownParamMessage(name, PARAM_SPECS));
  }
  const text = typeof input === "number" ? String(input) : typeof input === "string" ? input : "";
  if (typeof input !== "number" && typeof input !== "string") {
    return {
      value: spec.default,
      problem: `${spec.key}=${show(input)} is not a number; using ${spec.default} (allowed: ${describeRange(spec)})`,
    };
  }
  return readNumber(spec, text);
}
