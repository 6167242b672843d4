// Which objects are retime's profiles (each with the reader the table's sampler uses), and what a
// file says of one. Apart from profile.ts so that the JSON writer can check and write a retimed
// lap without loading the retiming itself: the widget's first file has toJSON, not retime.

import type { Contour } from "../contour/contour.ts";
import { show } from "../params/show.ts";
import type { RetimeLimits } from "./limits.ts";
import type { ProfileReader } from "./profileReader.ts";

/** What a file needs of a retimed lap (a SpeedProfile has it). */
interface Lap {
  readonly limits: RetimeLimits;
  readonly length: number;
  readonly lapTime: number;
}

const readers = new WeakMap<object, ProfileReader>();

/** retime's own: `profile` is a speed profile, read by `reader`. */
export function registerProfile(profile: object, reader: ProfileReader): void {
  readers.set(profile, reader);
}

/** The reader of a profile from retime. @throws TypeError for anything else */
export function profileReader(profile: object): ProfileReader {
  const reader = readers.get(profile);
  if (reader === undefined) throw new TypeError(`profile must be a speed profile from retime, got ${show(profile)}`);
  return reader;
}

/** The JSON's `retime` object (docs/format.md): the limits given, the grip spelled out, the lap time. */
function recordOf(limits: RetimeLimits, lapTime: number): Record<string, number | string> {
  return { ...limits, grip: limits.grip ?? "box", lapTime };
}

/** What a file says of a retimed lap (its JSON's `retime` object). @throws TypeError for no profile */
export function retimeRecord(profile: Lap): Record<string, number | string> {
  profileReader(profile);
  return recordOf(profile.limits, profile.lapTime);
}

/**
 * A file's retimed lap of `contour` (`name`: the option's name), its limits and its record; null
 * for none.
 * @throws TypeError when it is no profile of retime, or the profile of another loop
 */
export function retimePart(
  profile: Lap | null | undefined,
  contour: Contour,
  name: string,
): { limits: RetimeLimits; record: Record<string, number | string> } | null {
  if (profile == null) return null;
  if (!readers.has(profile) || profile.length !== contour.length)
    throw new TypeError(`${name} must be retime(contour, limits) of this loop, got ${show(profile)}`);
  return { limits: profile.limits, record: recordOf(profile.limits, profile.lapTime) };
}
