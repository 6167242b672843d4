// docs/format.md's track keys in a share link (Tracks, v1 extension): `track` (the width w), `gap` (g,
// default 0) and `kmax` (a curvature cap, none by default). Written after the parameters, gap only
// when it is not 0 and kmax only when set, each number the shortest decimal that reads back to the
// same double; read by the format's rules, never throwing: a bad value is ignored with a sentence that
// names it and its range. With a track, n is 3 … 100 and w + g must be less than the bounds'
// smaller side (refused before any attempt): a link that breaks either is read as no track, with
// the sentence. The same checks serve the app's panel and the widget's attributes.

import { isDecimal } from "../params/decimal.ts";
import type { ContourParams } from "../params/params.ts";
import type { NumberRule } from "../params/numberRule.ts";
import { show } from "../params/show.ts";
import { checkTrackOptions, TRACK_VIA_POINTS } from "../track/keys.ts";

/** The share link's track keys, in the order a link writes them. */
export const TRACK_KEYS = ["track", "gap", "kmax"] as const;
export type TrackKey = (typeof TRACK_KEYS)[number];

/** A track's keys, checked: width w, gap g, and kmax only when a cap is set. */
export interface TrackKeys {
  readonly width: number;
  readonly gap: number;
  readonly kmax?: number;
}

/** The option each key sets. */
export type TrackOption = "width" | "gap" | "kmax";
const OPTION: Record<TrackKey, TrackOption> = { track: "width", gap: "gap", kmax: "kmax" };
const KEY: Record<TrackOption, TrackKey> = { width: "track", gap: "gap", kmax: "kmax" };

/**
 * the format's ranges, as the panel's number rule takes them (`open`: the lower end is excluded):
 * 0 < w ≤ 100 000, 0 ≤ g ≤ 100 000, 0 < kmax ≤ 1 000 000.
 */
export const TRACK_RULES: Readonly<Record<TrackOption, NumberRule>> = Object.freeze({
  width: Object.freeze({ label: "track width", min: 0, max: 100_000, open: true }),
  gap: Object.freeze({ label: "track gap", min: 0, max: 100_000 }),
  kmax: Object.freeze({ label: "κ max", min: 0, max: 1_000_000, open: true }),
});

/** The range of an option in the format's words: "0 < track ≤ 100000". */
export function trackRange(option: TrackOption): string {
  const rule = TRACK_RULES[option];
  return `${rule.min} ${rule.open ? "<" : "≤"} ${KEY[option]} ≤ ${rule.max}`;
}

/** Whether `key` is one of the track keys. */
export function isTrackKey(key: string): key is TrackKey {
  return (TRACK_KEYS as readonly string[]).includes(key);
}

/** Why `value` cannot be the option (a sentence naming the key, the value and the range), or undefined. */
export function trackValueProblem(option: TrackOption, value: unknown, typed?: string): string | undefined {
  const rule = TRACK_RULES[option];
  const ok =
    typeof value === "number" &&
    Number.isFinite(value) &&
    (rule.open ? value > rule.min : value >= rule.min) &&
    value <= rule.max;
  if (ok) return undefined;
  const got = typed ?? (typeof value === "number" ? String(value) : show(value));
  const what = typeof value === "number" && !Number.isNaN(value) ? "is out of range" : "is not a number";
  return `${KEY[option]}=${got} ${what} (allowed: ${trackRange(option)})`;
}

/**
 * Why a track cannot be drawn with these parameters, before any attempt (docs/format.md: n from 3 to 100;
 * w + g less than the smaller side of the bounds), or null.
 */
export function trackFitProblem(params: Readonly<ContourParams>, track: TrackKeys, hasVia = false): string | null {
  const n = params.viaPointCount;
  const { min, max } = TRACK_VIA_POINTS;
  if (!hasVia && (n < min || n > max)) return `a track needs n from ${min} to ${max}, got n=${n}`;
  const side = Math.min(params.maxX - params.minX, params.maxY - params.minY);
  if (!hasVia && !(track.width + track.gap < side)) {
    return `a track of width ${track.width} and gap ${track.gap} cannot fit: width + gap must be less than the smaller side of the bounds, ${side}`;
  }
  return null;
}

/** The keys checked and normalised (gap 0 when absent, kmax only when set), frozen. */
export function trackKeys(options: unknown): TrackKeys {
  const { width, gap, kmax } = checkTrackOptions(options);
  return Object.freeze(kmax === null ? { width, gap } : { width, gap, kmax });
}

/**
 * The track keys of checked options, as a query part without a leading "&" ("" for none).
 * @throws TypeError or RangeError naming the value and its range (checkTrackOptions)
 */
export function writeTrackQuery(track: TrackKeys | null | undefined): string {
  if (track === null || track === undefined) return "";
  const { width, gap, kmax } = trackKeys(track);
  // String(v) of a finite number up to 1e6 is digits, ".", "e" and "-": nothing to escape.
  const parts = [`track=${String(width)}`];
  if (gap !== 0) parts.push(`gap=${String(gap)}`);
  if (kmax !== undefined) parts.push(`kmax=${String(kmax)}`);
  return parts.join("&");
}

/** One key's text read as its option, or the sentence why it is ignored. */
export function readTrackValue(key: TrackKey, text: string): { value?: number; problem?: string } {
  const trimmed = text.trim();
  const option = OPTION[key];
  if (trimmed === "") return { problem: `${key} is empty (allowed: ${trackRange(option)})` };
  const decimal = isDecimal(trimmed);
  const problem = trackValueProblem(
    option,
    decimal ? Number(trimmed) : trimmed,
    decimal ? show(trimmed).slice(1, -1) : undefined,
  );
  if (problem !== undefined) return { problem };
  return { value: Number(trimmed) };
}

/**
 * The track a link's keys say, or null (not a track): `texts` holds each track key's first value
 * as it came. Never throws; each key ignored appends one sentence to `problems`. gap and kmax
 * without a valid track are ignored with a sentence; a track whose n or width cannot be (docs/format.md:
 * refused before any attempt) is ignored, and the loop is the seed's ordinary draw. With `via`
 * (hasVia) the via points are the link's and validity is reported, not enforced.
 */
export function readTrackQuery(
  texts: ReadonlyMap<string, string>,
  params: Readonly<ContourParams>,
  hasVia: boolean,
  problems: string[],
): TrackKeys | null {
  if (![...texts.keys()].some(isTrackKey)) return null;
  const values: Partial<Record<TrackKey, number>> = {};
  for (const key of TRACK_KEYS) {
    const text = texts.get(key);
    if (text === undefined) continue;
    const read = readTrackValue(key, text);
    if (read.problem !== undefined) {
      const what = key === "track" ? "not a track" : key === "gap" ? "using gap=0" : "no cap";
      problems.push(`${read.problem}; ignored, ${what}`);
    } else values[key] = read.value;
  }
  if (values.track === undefined) {
    const others = (["gap", "kmax"] as const).filter((k) => values[k] !== undefined);
    if (others.length > 0) {
      const why = texts.has("track") ? "track is not valid" : "track is absent";
      problems.push(`${others.join(", ")} ignored: they apply only to a track of width track, and ${why}`);
    }
    return null;
  }
  const track = trackKeys({ width: values.track, gap: values.gap ?? 0, kmax: values.kmax });
  const fit = trackFitProblem(params, track, hasVia);
  if (fit !== null) {
    problems.push(`${fit}; track ignored, not a track`);
    return null;
  }
  return track;
}

/**
 * The value to use for one track option from anything a user typed (a widget attribute, a
 * panel field), or null with the sentence when it cannot be one. Shares the link's rules.
 */
export function correctTrackOption(option: TrackOption, input: unknown): { value: number | null; problem?: string } {
  if (typeof input === "number") {
    const problem = trackValueProblem(option, input);
    return problem === undefined ? { value: input } : { value: null, problem };
  }
  if (typeof input !== "string") return { value: null, problem: trackValueProblem(option, input) };
  const read = readTrackValue(KEY[option], input);
  return read.problem === undefined ? { value: read.value! } : { value: null, problem: read.problem };
}
