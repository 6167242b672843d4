import { checkContour } from "../contour/contourData.ts";
import type { Generated } from "../build/generate.ts";
import { LIMITS } from "../params/params.ts";
import { toQuery } from "../codec/query.ts";
import { trackPartOf, type TrackPart } from "./trackPart.ts";
import type { SpeedProfile } from "../retime/profile.ts";
import type { RetimeLimits } from "../retime/limits.ts";
import { retimePart } from "../retime/record.ts";

/** What a loop's files may add to it. */
export interface FileOptions {
  /**
   * The loop's retimed lap (retime(contour, limits) of this loop): the link carries its limits
   * and the JSON adds the format's `retime` object, last. Null or absent: none.
   */
  readonly retime?: SpeedProfile | null;
}

/**
 * The whole generated state as a JSON document: what a share URL means, spelled out. The same
 * seed and parameters give the same text, to the byte, in every engine and release of format 1.
 * fromJSON reads it back.
 *
 * A contour edited by hand (result.edited) adds `"edited": true` after `query`, and its `query`
 * carries `via`; with more than 1 000 via points no link can hold it (docs/format.md), so `query` is
 * null and the file alone keeps the edit, in `viaPoints`. Without edits the document is exactly
 * what format 1 always wrote. A track (generateTrack's result) adds its `track` object, last, and
 * its `query` carries the track keys; so does a retimed lap (options.retime) its `retime` object.
 *
 * @param result - the result of generate (or generatedFromData)
 * @param options - optional: `retime`, the loop's retimed lap
 * @returns the document, indented, ending in a newline
 * @example
 * const text = toJSON(generate({}, "misty-heron-42"));
 * JSON.parse(text).length; // L
 */
export function toJSON(result: Generated, options: FileOptions = {}): string {
  if (
    result === null ||
    typeof result !== "object" ||
    !Array.isArray(result.randomPoints) ||
    typeof result.seed !== "string"
  ) {
    throw new TypeError("toJSON expects the result of generate(params, seed)");
  }
  try {
    checkContour(result.contour);
  } catch {
    throw new TypeError("toJSON expects the result of generate(params, seed)");
  }
  const { contour } = result;
  const track = trackPartOf(result);
  const retime = retimePart(options?.retime, contour, "options.retime");
  const edited = result.edited === true;
  const linkable = isLinkable(result);
  const segments = [];
  for (let i = 0; i < contour.viaPointCount; i++) segments.push(contour.segmentCoefficients(i));
  const document = {
    format: "quintic-loops",
    formatVersion: result.formatVersion,
    seed: result.seed,
    query: linkable ? loopQuery(result, track, retime?.limits ?? null) : null,
    ...(edited ? { edited } : {}),
    params: result.params,
    viaPoints: result.viaPoints,
    segments,
    period: contour.period,
    length: contour.length,
    bounds: contour.bounds,
    randomPoints: result.randomPoints,
    // A track's one added object, last (docs/format.md, "Tracks").
    ...(track === null ? {} : { track: track.object }),
    ...(retime === null ? {} : { retime: retime.record }),
  };
  return `${JSON.stringify(document, null, 2)}\n`;
}

/** Whether a link can hold the loop: edits of more than 1 000 via points cannot (docs/format.md). */
export function isLinkable(result: Generated): boolean {
  return result.edited !== true || result.viaPoints.length <= LIMITS.maxLinkViaPoints;
}

/** The share link's query of a loop (its edits, track keys and retiming limits included). */
export function loopQuery(result: Generated, track: TrackPart | null, retime: RetimeLimits | null): string {
  return toQuery(result.params, result.seed, result.edited === true ? result.viaPoints : null, {
    track: track?.keys ?? null,
    retime,
  });
}
