// `generate`'s retimed and robot formats: the limits as flags (--vmax, --alat, --along, --adec,
// --grip: the share link's keys, read by parseQuery's rules but strictly: a value a link would
// ignore is a usage error, in its sentence), and the files: the retimed table (CSV, JSON), the
// Crazyflie CSV, ROS 2 Path and MultiDOFJointTrajectory YAML, TUMFTM's race trajectory.

import {
  parseQuery,
  retime,
  toRetimedCSV,
  toRetimedJSON,
  type Generated,
  type RetimeLimits,
  type SpeedProfile,
} from "../core/index.ts";
import { toCrazyflieCSV, toRosMultiDOFYAML, toRosPathYAML, toTumRaceline } from "../formats/index.ts";
import { quote, UsageError } from "./errors.ts";

export const DRIVE_FORMATS = [
  "retimed-csv",
  "retimed-json",
  "crazyflie-csv",
  "ros-path-yaml",
  "ros-multidof-yaml",
  "tum-raceline",
] as const;
export type DriveFormat = (typeof DRIVE_FORMATS)[number];

/** The formats that need limits (a retimed lap); the Crazyflie file is the loop's own timing. */
const NEEDS_LIMITS: readonly DriveFormat[] = ["retimed-csv", "retimed-json", "tum-raceline"];
const LIMIT_KEYS = ["vmax", "alat", "along", "adec", "grip"] as const;

export const DRIVE_OPTIONS = {
  vmax: { type: "string" },
  alat: { type: "string" },
  along: { type: "string" },
  adec: { type: "string" },
  grip: { type: "string" },
  rows: { type: "string" },
  by: { type: "string" },
  duration: { type: "string" },
  scale: { type: "string" },
  height: { type: "string" },
  yaw: { type: "string" },
} as const;

type Values = Record<string, string | boolean | undefined>;
const textOf = (values: Values, name: string) => (typeof values[name] === "string" ? values[name] : undefined);

export function isDriveFormat(format: string): format is DriveFormat {
  return (DRIVE_FORMATS as readonly string[]).includes(format);
}

/**
 * The limits the flags give, or null when none is given.
 * @throws UsageError naming the flag, the value and what is allowed
 */
export function readLimits(values: Values): RetimeLimits | null {
  const search = new URLSearchParams();
  for (const key of LIMIT_KEYS) {
    const v = textOf(values, key);
    if (v !== undefined) search.set(key, v);
  }
  if ([...search.keys()].length === 0) return null;
  const parsed = parseQuery(search);
  if (parsed.problems.length > 0) {
    const problem = parsed.problems[0].replace(/; (ignored|using grip=box).*$/, "");
    const alone = / ignored: retiming applies only with a top speed vmax.*/;
    throw new UsageError(`--${problem.replace(alone, " goes with --vmax (retiming applies only with a top speed)")}`);
  }
  return parsed.retime;
}

/**
 * The retimed lap the limit flags give (null: none), which the loop's own files (json, svg, csv,
 * query) carry as the app's do: the limits in the link, the `retime` object in the JSON.
 * @throws UsageError for limits the core refuses, or a loop with no retimed lap
 */
export function retimeOfFlags(generated: Generated, values: Values): SpeedProfile | null {
  const limits = readLimits(values);
  if (limits === null) return null;
  try {
    return retime(generated.contour, limits);
  } catch (error) {
    throw new UsageError(`--vmax: ${(error as Error).message}`);
  }
}

function positive(values: Values, name: string, fallback: number | undefined): number | undefined {
  const raw = textOf(values, name);
  if (raw === undefined) return fallback;
  const v = Number(raw.trim());
  if (!/^[+]?(\d+(\.\d*)?|\.\d+)(e[-+]?\d+)?$/i.test(raw.trim()) || !(v > 0) || !Number.isFinite(v)) {
    throw new UsageError(`--${name} ${quote(raw)} is not allowed (allowed: a number above 0)`);
  }
  return v;
}

/**
 * One loop in a retimed or robot format.
 * @throws UsageError for flags that do not fit the format, or limits the core refuses
 */
export function driveDocument(generated: Generated, format: DriveFormat, values: Values): string {
  const limits = readLimits(values);
  if (NEEDS_LIMITS.includes(format) && limits === null) {
    throw new UsageError(
      `--format ${format} is a retimed lap: give its limits, at least --vmax (e.g. --vmax 30 --alat 9.81)`,
    );
  }
  const rowsText = textOf(values, "rows");
  const rows = rowsText === undefined ? 1000 : Number(rowsText);
  if (!Number.isInteger(rows) || rows < 1 || rows > 10_000_000 || !/^\d+$/.test(rowsText ?? "1000")) {
    throw new UsageError(`--rows ${quote(rowsText ?? "")} is not allowed (allowed: a whole number from 1 to 10000000)`);
  }
  const byText = textOf(values, "by") ?? "time";
  if (byText !== "time" && byText !== "length") {
    throw new UsageError(`--by ${quote(byText)} is not allowed (allowed: time, length)`);
  }
  const by: "time" | "length" = byText;
  const duration = positive(values, "duration", undefined);
  const scale = positive(values, "scale", 1);
  const { contour } = generated;
  try {
    switch (format) {
      case "retimed-csv":
        return toRetimedCSV(contour, limits!, { count: rows, by });
      case "retimed-json":
        return toRetimedJSON(generated, limits!, { count: rows, by });
      case "tum-raceline":
        return toTumRaceline(contour, limits!, { count: rows, scale });
      case "crazyflie-csv": {
        const yaw = textOf(values, "yaw") ?? "zero";
        if (yaw !== "zero" && yaw !== "tangent") {
          throw new UsageError(`--yaw ${quote(yaw)} is not allowed (allowed: zero, tangent)`);
        }
        const height = textOf(values, "height") === undefined ? 1 : Number(textOf(values, "height"));
        return toCrazyflieCSV(contour, { duration, scale, height, yaw }).csv;
      }
      case "ros-path-yaml":
      case "ros-multidof-yaml": {
        const options = {
          count: rows,
          by,
          scale,
          ...(limits !== null ? { limits } : {}),
          ...(duration !== undefined ? { duration } : {}),
        };
        return format === "ros-path-yaml" ? toRosPathYAML(contour, options) : toRosMultiDOFYAML(contour, options);
      }
    }
  } catch (error) {
    if (error instanceof UsageError) throw error;
    throw new UsageError(`--format ${format}: ${(error as Error).message}`);
  }
}
