// The Drive folder's files: the retimed table (docs/format.md's Retiming: CSV written a block at
// a time, JSON) and the files robots load (src/formats: the Crazyflie's piecewise polynomials,
// ROS 2 nav_msgs/Path and MultiDOFJointTrajectory YAML, the TUM raceline). Rows and their
// spacing are the trajectory table's settings; the retimed files need the Drive limits; the
// Crazyflie file is the retimed lap's fitted pieces with limits, the loop's own quintics (in its
// lap duration) without, and so are the ROS files.

import { retimedCSVChunks, toRetimedJSON, type Generated, type RetimeLimits } from "../../core/index.ts";
import {
  toCrazyflieCSV,
  toRetimedCrazyflieCSV,
  toRosMultiDOFYAML,
  toRosPathYAML,
  toTumRaceline,
} from "../../formats/index.ts";
import { fileBase, saveBlob, saveText } from "../files/download.ts";
import { lapDuration } from "../files/tableExports.ts";
import type { TableSettings } from "../store/viewSettings.ts";

export type DriveFile = "retimedCSV" | "retimedJSON" | "crazyflie" | "rosPath" | "rosMultiDOF" | "tumRaceline";

/** What a retimed file says when no limits are set. */
export const NEEDS_LIMITS = "needs the Drive limits: set vmax (top speed) first";

function rowsOf(tables: TableSettings): { count: number; by: "time" | "length" } {
  return { count: tables.trajectoryRows, by: tables.trajectoryBy };
}

/**
 * Writes one file of `generated` and returns what to tell the user (the file's name, a note).
 * @throws Error with the sentence why the file cannot be written (no limits, a bad value)
 */
export function saveDriveFile(
  file: DriveFile,
  generated: Generated,
  limits: Readonly<RetimeLimits> | null,
  tables: TableSettings,
): string {
  const base = fileBase(generated.seed);
  const rows = rowsOf(tables);
  const need = (what: string): RetimeLimits => {
    if (limits === null) throw new Error(`${what} ${NEEDS_LIMITS}`);
    return { ...limits };
  };
  const own = { count: rows.count, by: rows.by, duration: lapDuration(generated, tables) };
  const lap = limits === null ? own : { count: rows.count, by: rows.by, limits: { ...limits } };
  const tag = limits === null ? "own" : "retimed";
  switch (file) {
    case "retimedCSV": {
      const chunks = [...retimedCSVChunks(generated.contour, need("The retimed CSV"), rows)];
      const name = `${base}-retimed-${rows.count}-by-${rows.by}.csv`;
      saveBlob(name, new Blob(chunks, { type: "text/csv" }));
      return `Saved ${name}`;
    }
    case "retimedJSON": {
      const name = `${base}-retimed-${rows.count}-by-${rows.by}.json`;
      saveText(name, toRetimedJSON(generated, need("The retimed JSON"), rows), "application/json");
      return `Saved ${name}`;
    }
    case "crazyflie": {
      if (limits !== null) {
        // The retimed lap: fitted 7th-order pieces, with the fit's measured errors.
        const fit = toRetimedCrazyflieCSV(generated.contour, { ...limits });
        const name = `${base}-crazyflie-retimed.csv`;
        saveText(name, fit.csv, "text/csv");
        const errors = `position within ${fit.fitError.toPrecision(2)}, velocity within ${fit.velocityError.toPrecision(2)}`;
        return `Saved ${name} (${fit.pieceCount} fitted pieces, ${errors})${fit.note === null ? "" : `: ${fit.note}`}`;
      }
      const out = toCrazyflieCSV(generated.contour, { duration: own.duration });
      const name = `${base}-crazyflie.csv`;
      saveText(name, out.csv, "text/csv");
      return `Saved ${name} (${out.pieceCount} pieces, the loop's own timing in ${own.duration} s)${out.note === null ? "" : `: ${out.note}`}`;
    }
    case "rosPath": {
      const name = `${base}-ros-path-${tag}.yaml`;
      saveText(name, toRosPathYAML(generated.contour, lap), "application/yaml");
      return `Saved ${name}`;
    }
    case "rosMultiDOF": {
      const name = `${base}-ros-multidof-${tag}.yaml`;
      saveText(name, toRosMultiDOFYAML(generated.contour, lap), "application/yaml");
      return `Saved ${name}`;
    }
    case "tumRaceline": {
      const name = `${base}-raceline.csv`;
      saveText(name, toTumRaceline(generated.contour, need("The TUM raceline"), { count: rows.count }), "text/csv");
      return `Saved ${name}`;
    }
  }
}
