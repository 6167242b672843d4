// A track's JSON: the loop's JSON export (export/json.ts), which for a track carries the track
// keys in its `query` and the format's one added object, last:
// "track": { "width", "gap", "kmax" (when set), "attempts" (absent with hand-set via points),
// "start": { "t", "s", "x", "y", "dx", "dy" } }. This writer only insists on being given a track.

import { toJSON } from "../export/json.ts";
import type { TrackLoop } from "../track/handTrack.ts";
import { checkGeneratedTrack } from "./common.ts";

/**
 * The track's JSON document: toJSON's fields, then `track` (docs/format.md, "Tracks").
 * @param generated - the result of generateTrack
 * @returns the document, indented by two spaces, ending in a newline
 * @example
 * JSON.parse(toTrackJSON(generateTrack({}, "misty-heron-42", { width: 20, gap: 10 }))).track.attempts;
 */
export function toTrackJSON(generated: TrackLoop): string {
  return toJSON(checkGeneratedTrack(generated, "toTrackJSON"));
}
