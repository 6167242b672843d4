// The track keys and their rules, apart from the draw and the checks, so that a link's parser
// (codec/trackQuery.ts) and a page that only reads links do not carry the whole track machinery.

import { show } from "../params/show.ts";

/** the format's relative margin: anything closer to failing counts as failing. */
export const TRACK_MARGIN = 1e-6;

/** The track's keys: width w, gap g (default 0), an optional curvature cap. */
export interface TrackOptions {
  readonly width: number;
  readonly gap?: number;
  readonly kmax?: number;
}

/** docs/format.md: at most this many draws. */
export const MAX_ATTEMPTS = 1000;
/** docs/format.md: n for a track. */
export const TRACK_VIA_POINTS = Object.freeze({ min: 3, max: 100 } as const);
const RANGES = { width: [0, 100_000], gap: [0, 100_000], kmax: [0, 1_000_000] } as const;

/**
 * Checks the track keys: a sentence naming the value and its range.
 * @param options - { width, gap (default 0), kmax (optional) }
 * @returns the checked keys, gap 0 and kmax null when absent
 * @throws TypeError or RangeError naming the key, the value and its range
 */
export function checkTrackOptions(options: unknown): { width: number; gap: number; kmax: number | null } {
  if (typeof options !== "object" || options === null)
    throw new TypeError(`track options must be an object { width, gap, kmax }, got ${show(options)}`);
  const o = options as Record<string, unknown>;
  const read = (name: "width" | "gap" | "kmax", fallback: number | null): number | null => {
    const value = o[name];
    if (value === undefined && fallback !== undefined && name !== "width") return fallback;
    const [lo, hi] = RANGES[name];
    const open = name === "gap" ? "0 ≤" : "0 <";
    if (typeof value !== "number" || !Number.isFinite(value))
      throw new TypeError(`track ${name} must be a number, ${open} ${name} ≤ ${hi}, got ${show(value)}`);
    if (!(name === "gap" ? value >= lo : value > lo) || value > hi)
      throw new RangeError(`track ${name} must be ${open} ${name} ≤ ${hi}, got ${show(value)}`);
    return value;
  };
  const width = read("width", null) as number;
  const gap = read("gap", 0) as number;
  const kmax = read("kmax", null);
  return { width, gap, kmax };
}
