// Reading an exported JSON file (toJSON's) back into the state it describes. A file comes from
// anywhere: this never throws, bounds the work before parsing, reads only the fields that define
// the state and takes none of them on trust. Either the whole state comes back, corrected where
// docs/format.md's readers correct (values clamped or rounded, each with a sentence), or nothing does.

import { FORMAT_VERSION } from "../build/generate.ts";
import { VIA_FIELDS } from "../build/handViaPoints.ts";
import {
  LIMITS,
  ORDERED_PAIRS,
  PARAM_SPECS,
  describeRange,
  nearestAllowed,
  seedProblem,
  type ContourParams,
} from "../params/params.ts";
import { show } from "../params/show.ts";
import { truncateSeed } from "./query.ts";
import { readRetimeQuery } from "./retimeQuery.ts";
import { readTrackQuery, type TrackKeys } from "./trackQuery.ts";
import type { RetimeLimits } from "../retime/limits.ts";
import { isTrajectoryTable, trajectoryTableProblem } from "./trajectoryFile.ts";
import type { ViaPoint } from "../spline/segments.ts";

/** What an exported JSON file says: the state to generate, or nulls and the reason. */
export interface ParsedJSON {
  /** null when the file could not be read; then seed and viaPoints are null too. */
  params: ContourParams | null;
  seed: string | null;
  /** The via points set by hand, or null: the file is the seed's draw (or was not read). */
  viaPoints: ViaPoint[] | null;
  /** One sentence for each value corrected, or the one reason the file was refused. */
  problems: string[];
  /** A track's keys (its JSON's `track` object, its link's track keys); absent or null: not a track. */
  track?: TrackKeys | null;
  /** The driving limits (its JSON's `retime` object, its link's keys); absent or null: none. */
  retime?: RetimeLimits | null;
}

/**
 * An export's `track` or `retime` object read by the link's rules: each field given as the text a
 * link would carry (numbers as JavaScript writes them), so the ranges and sentences are the link's.
 */
function objectTexts(value: unknown, name: string, keys: readonly string[], problems: string[]): Map<string, string> {
  const texts = new Map<string, string>();
  if (value === undefined) return texts;
  if (value === null || typeof value !== "object" || Array.isArray(value)) {
    problems.push(`${name} must be an object, got ${show(value)}; ignored`);
    return texts;
  }
  for (const key of keys) {
    const v = (value as Record<string, unknown>)[key];
    if (v === undefined || v === null) continue;
    if (typeof v === "number" || typeof v === "string") texts.set(key, String(v));
    else problems.push(`${name}.${key} must be a number, got ${show(v)}; ignored`);
  }
  return texts;
}

/**
 * Longest text read, in UTF-16 units: the largest export (10 000 via points, 100 000 random
 * points, every number at full length) is about 20 MB; anything much longer is not one.
 */
export const MAX_JSON_LENGTH = 32 * 1024 * 1024;
/** Deepest nesting read: an export nests 4 deep (document, segments, segment, coefficients). */
const MAX_DEPTH = 8;
const FORMAT = "quintic-loops";

class Refusal extends Error {}

function refuse(reason: string): never {
  throw new Refusal(reason);
}

/** Nesting depth of the JSON text, counting brackets outside strings; stops past `limit`. */
function nestingDepth(text: string, limit: number): number {
  let depth = 0;
  let deepest = 0;
  let inString = false;
  for (let k = 0; k < text.length; k++) {
    const c = text.charCodeAt(k);
    if (inString) {
      if (c === 0x5c)
        k++; // a backslash escapes the next unit
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) {
      if (++depth > deepest && (deepest = depth) > limit) return deepest;
    } else if (c === 0x5d || c === 0x7d) depth--;
  }
  return deepest;
}

/**
 * Whether any object in the parsed value has an own `__proto__` key: JSON.parse makes one an
 * ordinary key, harmless until someone spreads or merges the object, and no export has one.
 * Recursive: the depth is bounded already.
 */
function holdsProtoKey(value: unknown): boolean {
  if (value === null || typeof value !== "object") return false;
  if (Array.isArray(value)) return value.some(holdsProtoKey);
  if (Object.hasOwn(value, "__proto__")) return true;
  return Object.values(value).some(holdsProtoKey);
}

/** An object read from the file (a plain one, not an array). */
function record(value: unknown, name: string): Record<string, unknown> {
  if (value === null || typeof value !== "object" || Array.isArray(value)) {
    refuse(`${name} must be an object, got ${show(value)}`);
  }
  return value as Record<string, unknown>;
}

function field(object: Record<string, unknown>, key: string): unknown {
  return Object.hasOwn(object, key) ? object[key] : undefined;
}

function readParams(value: unknown, problems: string[]): ContourParams {
  const object = record(value, "params");
  const params = {} as ContourParams;
  for (const spec of PARAM_SPECS) {
    const raw = field(object, spec.name);
    if (typeof raw !== "number") {
      refuse(`params.${spec.name} must be ${describeRange(spec)}, got ${raw === undefined ? "nothing" : show(raw)}`);
    }
    // A number in JSON may still be out of range, fractional or (1e999) infinite: corrected as
    // a link's value is.
    const used = nearestAllowed(spec, raw);
    if (used !== raw) {
      const why =
        !Number.isFinite(raw) || raw < spec.min || raw > spec.max ? "is out of range" : "is not a whole number";
      problems.push(`params.${spec.name}=${raw} ${why}; using ${used} (allowed: ${describeRange(spec)})`);
    }
    params[spec.name] = used;
  }
  for (const [lo, hi] of ORDERED_PAIRS) {
    if (params[lo] > params[hi]) {
      problems.push(`params.${lo}=${params[lo]} is above params.${hi}=${params[hi]}; swapped them`);
      [params[lo], params[hi]] = [params[hi], params[lo]];
    }
  }
  return params;
}

function readSeed(value: unknown, problems: string[]): string {
  if (typeof value !== "string" || value === "") refuse(`seed must be text of 1 to 64 characters, got ${show(value)}`);
  const cut = truncateSeed(value);
  const problem = seedProblem(cut.seed);
  if (problem !== null) refuse(problem);
  if (cut.problem !== undefined) problems.push(cut.problem);
  return cut.seed;
}

function readViaPoints(value: unknown, problems: string[]): ViaPoint[] {
  const max = LIMITS.maxViaPoints;
  if (!Array.isArray(value)) refuse(`viaPoints must be an array of 1 to ${max} via points, got ${show(value)}`);
  if (value.length < 1 || value.length > max) {
    refuse(`viaPoints must hold 1 to ${max} via points, got ${value.length}`);
  }
  const limit = LIMITS.maxViaValue;
  const points: ViaPoint[] = [];
  let clamped = 0;
  for (let i = 0; i < value.length; i++) {
    const object = record(value[i], `viaPoints[${i}]`);
    const point = {} as ViaPoint;
    for (const key of VIA_FIELDS) {
      const v = field(object, key);
      if (typeof v !== "number") refuse(`viaPoints[${i}].${key} must be a number, got ${show(v)}`);
      if (v >= -limit && v <= limit) point[key] = v;
      else {
        point[key] = v > 0 ? limit : -limit;
        if (clamped++ === 0) {
          problems.push(
            `viaPoints[${i}].${key}=${v} is out of range; using ${point[key]} (allowed: ${-limit} to ${limit})`,
          );
        }
      }
    }
    points.push(point);
  }
  if (clamped > 1) problems[problems.length - 1] += ` (and ${clamped - 1} more values out of range, clamped alike)`;
  return points;
}

function read(text: unknown): ParsedJSON {
  const problems: string[] = [];
  if (typeof text !== "string") refuse(`the file must be text, got ${show(text)}`);
  if (text.length > MAX_JSON_LENGTH) {
    refuse(
      `the file is ${text.length} characters long, more than the ${MAX_JSON_LENGTH} read (the largest export is about 20 MB)`,
    );
  }
  if (text.trim() === "") refuse("the file is empty");
  if (nestingDepth(text, MAX_DEPTH) > MAX_DEPTH) {
    refuse(`the file nests arrays or objects more than ${MAX_DEPTH} deep; an export nests 4`);
  }
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch {
    refuse("the file is not JSON (it does not parse)");
  }
  if (holdsProtoKey(parsed)) refuse('the file holds a "__proto__" key, which no export has');
  const root = record(parsed, "the file");
  if (isTrajectoryTable(root)) return readTrajectoryTable(root, problems);
  const format = field(root, "format");
  if (format !== FORMAT)
    refuse(`the file is not a Quintic Loops export (its format is ${show(format)}, not "${FORMAT}")`);
  const version = field(root, "formatVersion");
  if (version !== FORMAT_VERSION) {
    refuse(`the file's formatVersion is ${show(version)}; this release reads format ${FORMAT_VERSION}`);
  }
  const seed = readSeed(field(root, "seed"), problems);
  const params = readParams(field(root, "params"), problems);
  const edited = field(root, "edited") ?? false;
  if (typeof edited !== "boolean") refuse(`edited must be true, false or absent, got ${show(edited)}`);
  let viaPoints: ViaPoint[] | null = null;
  if (edited) {
    viaPoints = readViaPoints(field(root, "viaPoints"), problems);
    if (params.viaPointCount !== viaPoints.length) {
      problems.push(
        `params.viaPointCount=${params.viaPointCount} disagrees with the ${viaPoints.length} via points; using ${viaPoints.length}`,
      );
      params.viaPointCount = viaPoints.length;
    }
  }
  // A track's object names its keys by option (width, gap, kmax); the link reads them as track, gap, kmax.
  const trackTexts = objectTexts(field(root, "track"), "track", ["width", "gap", "kmax"], problems);
  const width = trackTexts.get("width");
  trackTexts.delete("width");
  if (width !== undefined) trackTexts.set("track", width);
  const track = readTrackQuery(trackTexts, params, viaPoints !== null, problems);
  const retimeTexts = objectTexts(field(root, "retime"), "retime", ["vmax", "alat", "along", "adec", "grip"], problems);
  const retime = readRetimeQuery(retimeTexts, problems);
  return { params, seed, viaPoints, problems, track, retime };
}

/**
 * The app's trajectory table (toTrajectoryJSON's): its seed and parameters when its rows are the
 * seed's own loop (trajectoryFile.ts); an edited loop's table holds no via points to read.
 */
function readTrajectoryTable(root: Record<string, unknown>, problems: string[]): ParsedJSON {
  const version = field(root, "formatVersion");
  if (version !== FORMAT_VERSION) {
    refuse(`the trajectory table's formatVersion is ${show(version)}; this release reads format ${FORMAT_VERSION}`);
  }
  const seed = readSeed(field(root, "seed"), problems);
  const params = readParams(field(root, "params"), problems);
  // Corrected values describe another loop than the one sampled: the rows cannot be checked.
  if (problems.length > 0) refuse(`the trajectory table's ${problems[0]}`);
  const problem = trajectoryTableProblem(root, params, seed);
  if (problem !== null) refuse(problem);
  return { params, seed, viaPoints: null, problems };
}

/**
 * Reads an exported JSON file (toJSON's) back into the state it describes, for generate; the
 * app's trajectory table (toTrajectoryJSON's) too, as the seed's loop it was sampled from (an
 * edited loop's table is refused: it holds no via points). Only
 * format, formatVersion, seed, params, edited, (when edited) viaPoints, a track's `track` and a
 * retimed loop's `retime` limits are read; the rest is
 * derived from them and written anew by toJSON, so `toJSON(generate(params, seed, viaPoints))`
 * gives the file's bytes again. Values out of range are corrected as a share link's are, each
 * with a sentence. Never throws: a file that is not an export (not JSON, another format or
 * version, a field missing or of the wrong kind, too long, nested too deep, a `__proto__` key)
 * gives null for params, seed and viaPoints and one sentence saying why.
 *
 * @param text - the file's text
 * @returns params, seed and viaPoints (null: the seed's draw), or nulls, and the problems
 * @example
 * const { params, seed, viaPoints, problems } = fromJSON(await file.text());
 * if (params !== null && seed !== null) show(generate(params, seed, viaPoints));
 * else notice(problems[0]);
 */
export function fromJSON(text: string): ParsedJSON {
  try {
    return read(text);
  } catch (error) {
    if (!(error instanceof Refusal)) {
      // Not expected; still never an exception for the caller.
      return { params: null, seed: null, viaPoints: null, problems: ["the file could not be read"] };
    }
    return { params: null, seed: null, viaPoints: null, problems: [error.message] };
  }
}
