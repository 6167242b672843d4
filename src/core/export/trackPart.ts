// A loop's track in its files: generateTrack's result (or a hand-edited track the app hands on)
// carries `track`, and its JSON export adds the format's `track` object while its link carries
// the track keys, so that the file and the link read back to the same track. A loop without one
// keeps every byte it always had.

import type { Generated } from "../build/generate.ts";
import type { TrackKeys } from "../codec/trackQuery.ts";
import { show } from "../params/show.ts";

/** The keys for the link and the `track` object for the JSON, in the format's order. */
export interface TrackPart {
  readonly keys: TrackKeys;
  readonly object: Record<string, unknown>;
}

const finite = (v: unknown): v is number => typeof v === "number" && Number.isFinite(v);

/**
 * The loop's track part, or null when it has no `track`.
 * @throws TypeError when `track` is there but is not a track object (a width, a gap, a start pose)
 */
export function trackPartOf(result: Generated): TrackPart | null {
  const track = (result as { track?: unknown }).track;
  if (track === undefined || track === null) return null;
  const t = track as Record<string, unknown>;
  const start = t.start as Record<string, unknown> | null | undefined;
  const pose = ["t", "s", "x", "y", "dx", "dy"] as const;
  const kmax = t.kmax ?? null;
  if (
    !finite(t.width) ||
    !(t.width > 0) ||
    !finite(t.gap) ||
    !(t.gap >= 0) ||
    !(kmax === null || (finite(kmax) && kmax > 0)) ||
    typeof start !== "object" ||
    start === null ||
    !pose.every((k) => finite(start[k])) ||
    !(t.attempts === undefined || (Number.isInteger(t.attempts) && (t.attempts as number) >= 1))
  ) {
    throw new TypeError(
      `a loop's track must be generateTrack's { width, gap, kmax, attempts, start }, got ${show(track)}`,
    );
  }
  const keys: TrackKeys = kmax === null ? { width: t.width, gap: t.gap } : { width: t.width, gap: t.gap, kmax };
  const object = {
    ...keys,
    // Hand-set via points are no draw: no attempts (docs/format.md).
    ...(result.edited === true || t.attempts === undefined ? {} : { attempts: t.attempts }),
    start: Object.fromEntries(pose.map((k) => [k, start[k]])),
  };
  return { keys, object };
}
