// The files track tools read, saved from the Track folder: the TUM / f1tenth centre-line CSV, the
// ROS map (its PNG and YAML, two files saved one after the other, the YAML naming the PNG), the
// edges as SVG and the track's JSON. The core writes each (src/core/trackFiles); this file only
// hands them the loop on screen as a track and names the files after the seed. A track whose via
// points were set by hand is exported too (validity is reported, not enforced), without attempts.

import { toRosMap, toTrackJSON, toTrackSVG, toTumCSV, type Generated, type TrackLoop } from "../../core/index.ts";
import type { SceneTrack } from "../../render/index.ts";
import { fileBase, saveBlob, saveText } from "../files/download.ts";

export type TrackFile = "tum-csv" | "ros-map" | "track-svg" | "track-json";

/** The loop on screen as generateTrack's result, or null when it is not a track (or has no start). */
export function asGeneratedTrack(generated: Generated, track: SceneTrack | null | undefined): TrackLoop | null {
  if (track === null || track === undefined || track.start === null) return null;
  const own = (generated as Partial<TrackLoop>).track;
  if (own !== undefined && generated.edited !== true) return generated as TrackLoop;
  const info = {
    width: track.width,
    gap: track.gap,
    ...(track.kmax === null ? {} : { kmax: track.kmax }),
    start: track.start,
    stats: track.stats,
  };
  // No attempts: hand-set via points are not a draw (docs/format.md: "absent with via").
  return Object.freeze({ ...generated, track: Object.freeze(info) });
}

/** Saves one track file; returns the sentence to show when it cannot be written. */
export function exportTrackFile(kind: TrackFile, generated: TrackLoop): string | null {
  const base = `${fileBase(generated.seed)}-track`;
  try {
    switch (kind) {
      case "tum-csv":
        saveText(`${base}.csv`, toTumCSV(generated), "text/csv");
        break;
      case "ros-map": {
        const image = `${base}.png`;
        const { png, yaml } = toRosMap(generated, { image });
        saveBlob(image, new Blob([png], { type: "image/png" }));
        saveText(`${base}.yaml`, yaml, "application/yaml");
        break;
      }
      case "track-svg":
        saveText(`${base}.svg`, toTrackSVG(generated), "image/svg+xml");
        break;
      case "track-json":
        saveText(`${base}.json`, toTrackJSON(generated), "application/json");
        break;
    }
  } catch (error) {
    return `The track file could not be written: ${(error as Error).message}`;
  }
  return null;
}
