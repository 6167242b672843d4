// What the track writers share: the check that they were given generateTrack's result, and the
// checks of their numeric options (a sentence naming the option, its value and its range).

import { checkContour } from "../contour/contourData.ts";
import type { TrackLoop } from "../track/handTrack.ts";
import { show } from "../params/show.ts";

/** The result of generateTrack, checked: a contour and a track object with a width and a start. */
export function checkGeneratedTrack(generated: unknown, writer: string): TrackLoop {
  const g = generated as TrackLoop | null;
  const expects = `${writer} expects the result of generateTrack(params, seed, { width })`;
  if (g === null || typeof g !== "object" || typeof g.track !== "object" || g.track === null)
    throw new TypeError(expects);
  const { width, start } = g.track;
  if (typeof width !== "number" || !(width > 0) || !Number.isFinite(width) || typeof start?.s !== "number")
    throw new TypeError(expects);
  try {
    checkContour(g.contour);
  } catch {
    throw new TypeError(expects);
  }
  return g;
}

/** Refuses option names the writer does not know (a misspelt option would be silently ignored). */
export function checkOptionNames(writer: string, options: unknown, names: readonly string[]): Record<string, unknown> {
  if (options === undefined) return {};
  if (options === null || typeof options !== "object" || Array.isArray(options))
    throw new TypeError(`${writer} options must be an object, got ${show(options)}`);
  for (const key of Object.keys(options)) {
    if (!names.includes(key))
      throw new TypeError(`${writer} has no option ${show(key)} (allowed: ${names.join(", ")})`);
  }
  return options as Record<string, unknown>;
}

/**
 * A number option in (0, max] (or [0, max] when `zero`), or the fallback when absent.
 * @throws TypeError or RangeError naming the option, its value and its range
 */
export function numberOption(
  name: string,
  value: unknown,
  fallback: number,
  max: number,
  what: string,
  zero = false,
): number {
  if (value === undefined) return fallback;
  const range = `${zero ? "0 ≤" : "0 <"} ${name} ≤ ${max} (${what})`;
  if (typeof value !== "number" || !Number.isFinite(value))
    throw new TypeError(`${name} must be a number, ${range}, got ${show(value)}`);
  if (!(zero ? value >= 0 : value > 0) || value > max)
    throw new RangeError(`${name} must be ${range}, got ${show(value)}`);
  return value;
}

/**
 * A seed in a comment line: as a JSON string, with the characters some readers take for line
 * breaks (YAML 1.1's U+0085, U+2028, U+2029; JSON already escapes CR and LF) escaped too.
 */
export function commentSeed(seed: string): string {
  return JSON.stringify(seed).replace(
    /[\u0085\u2028\u2029]/g,
    (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, "0")}`,
  );
}
