// The contour a command line asks for: the share link's keys as flags (--n 7 --T 12.5 …), or a
// share link itself (--query), flags winning. The same rules as parseQuery and correctParam, but
// strict: where a link is corrected ("using 1"), a command line is refused, naming the flag, the
// value and the allowed range, before any work.

import {
  FORMAT_KEY,
  FORMAT_VERSION,
  ORDERED_PAIRS,
  PARAM_SPEC,
  PARAM_SPECS,
  SEED_KEY,
  VIA_KEY,
  correctParam,
  describeRange,
  parseQuery,
  seedProblem,
  type ContourParams,
  type ParamSpec,
  type ViaPoint,
} from "../core/index.ts";
import { linkQuery } from "../core/internal.ts";
import { text, type Values } from "./args.ts";
import { quote, UsageError } from "./errors.ts";

/** What to generate: the parameters, the seed (null if none was given) and any hand-set via points. */
export interface ContourRequest {
  params: ContourParams;
  seed: string | null;
  viaPoints: ViaPoint[] | null;
  /** The share link's query of the request, for messages and `--format query`. */
  search: URLSearchParams;
  /** FLAG_KEYS the --query gave, as flags (--vmax …); merge them under the command line's flags. */
  queryFlags?: Record<string, string>;
  /** A file's track (--from a track's JSON, PNG, SVG…): drawn by the track rule again. */
  track?: { width: number; gap: number; kmax?: number } | null;
  /** A file's track whose via points were set by hand: its keys, for the loop's files (handTrack). */
  handTrack?: { width: number; gap: number; kmax?: number } | null;
}

const KNOWN_KEYS = [SEED_KEY, FORMAT_KEY, ...PARAM_SPECS.map((s) => s.key), VIA_KEY];
/** Keys a --query may carry that are flags of their own (the retiming limits, the track keys): a flag given beside it wins. */
export const FLAG_KEYS = ["vmax", "alat", "along", "adec", "grip", "track", "gap", "kmax"];

/** Why this text is refused for this parameter (parseQuery's rules, strictly), or null. */
export function paramTextProblem(spec: ParamSpec, value: string): string | null {
  const { problem } = correctParam(spec.name, value);
  if (problem === undefined) return null;
  const reason =
    /is empty|is not a number|is out of range|is not a whole number/.exec(problem)?.[0] ?? "is not allowed";
  return `${reason} (allowed: ${describeRange(spec)})`;
}

/**
 * Reads --query and the contour flags into one share link, checked strictly, then lets
 * parseQuery read it: the result is what the app would show for that link.
 * @throws UsageError in one line
 */
export function readContour(values: Values, options: { seedFlag: boolean }): ContourRequest {
  const search = new URLSearchParams();
  const from = new Map<string, string>();
  const queryFlags: Record<string, string> = {};
  const link = text(values, "query");
  if (link !== undefined) {
    // The link as parseQuery takes it: a whole URL, "?query", a bare query or the "#hash" form.
    const given = new URLSearchParams(linkQuery(link));
    for (const [key, value] of given) {
      if (FLAG_KEYS.includes(key)) {
        if (Object.hasOwn(queryFlags, key)) throw new UsageError(`--query: key ${quote(key)} is given more than once`);
        queryFlags[key] = value;
        continue;
      }
      if (!KNOWN_KEYS.includes(key)) {
        throw new UsageError(
          `--query: unknown key ${quote(key)} (allowed: ${[...KNOWN_KEYS, ...FLAG_KEYS].join(", ")})`,
        );
      }
      if (search.has(key)) throw new UsageError(`--query: key ${quote(key)} is given more than once`);
      if (!options.seedFlag && key === SEED_KEY) {
        throw new UsageError("--query: batch draws its own seeds (--seed-prefix); leave seed out of the query");
      }
      search.set(key, value);
      from.set(key, `--query ${key}`);
    }
  }
  const flags = options.seedFlag ? [SEED_KEY, ...PARAM_SPECS.map((s) => s.key), VIA_KEY] : KNOWN_KEYS.slice(2);
  for (const key of flags) {
    const value = text(values, key);
    if (value === undefined) continue;
    search.set(key, value);
    from.set(key, `--${key}`);
  }

  const fv = search.get(FORMAT_KEY);
  if (fv !== null && fv.trim() !== String(FORMAT_VERSION)) {
    throw new UsageError(`--query fv=${quote(fv)} is not a format this release knows (allowed: ${FORMAT_VERSION})`);
  }
  for (const spec of PARAM_SPECS) {
    const value = search.get(spec.key);
    if (value === null) continue;
    const problem = paramTextProblem(spec, value);
    if (problem !== null) throw new UsageError(`${from.get(spec.key)}=${quote(value)} ${problem}`);
  }
  const seed = search.get(SEED_KEY);
  if (seed !== null) {
    const problem = seedProblem(seed);
    if (problem !== null) throw new UsageError(`${from.get(SEED_KEY)}=${quote(seed)}: ${problem}`);
  }
  for (const [lo, hi] of ORDERED_PAIRS) {
    const a = PARAM_SPEC[lo];
    const b = PARAM_SPEC[hi];
    const low = Number(search.get(a.key) ?? a.default);
    const high = Number(search.get(b.key) ?? b.default);
    if (low > high) {
      const where = (spec: ParamSpec, value: number) =>
        from.has(spec.key) ? `${from.get(spec.key)}=${value}` : `${spec.key}=${value} (the default)`;
      throw new UsageError(`${where(a, low)} is above ${where(b, high)} (allowed: ${a.key} at most ${b.key})`);
    }
  }

  const parsed = parseQuery(search);
  if (parsed.problems.length > 0) {
    // What is left after the checks above is about the via points (docs/format.md's `via` key).
    const label = from.get(VIA_KEY) ?? "--query";
    const problem = parsed.problems[0].replace(/; using [^(]*\(/, " (").replace(/; ignoring via.*$/, "");
    throw new UsageError(`${label}: ${problem}`);
  }
  return { params: parsed.params, seed, viaPoints: parsed.viaPoints, search, queryFlags };
}

/** The retiming and track keys of --query as flags, under those given on the command line (they win). */
export function mergeQueryFlags(values: Values, request: ContourRequest): void {
  for (const [key, value] of Object.entries(request.queryFlags ?? {}))
    if (values[key] === undefined) values[key] = value;
}
