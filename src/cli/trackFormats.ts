// Tracks on the command line: --track W --gap G --kmax K (the format's keys, strictly: a bad value is a
// usage error naming the flag, the value and the range, before any attempt), generateTrack with its
// failure as a usage error (exit 2, nothing written), and the track files: tum-csv, ros-map (a PNG
// and its YAML, NAME.png and NAME.yaml), track-svg, and json with the format's `track` object.

import {
  checkTrackOptions,
  generateTrack,
  MAX_ATTEMPTS,
  TRACK_VIA_POINTS,
  toQuery,
  toRosMap,
  toTrackJSON,
  toTrackSVG,
  toTumCSV,
  type ContourParams,
  type Generated,
  type GeneratedTrack,
  type TrackLoop,
  type PaperSize,
  type SpeedProfile,
  type TrackOptions,
} from "../core/index.ts";
import { DRIVE_FORMATS, driveDocument, type DriveFormat } from "./drive.ts";
import { quote, UsageError } from "./errors.ts";

export const TRACK_FORMATS = ["tum-csv", "ros-map", "track-svg"] as const;
export type TrackFormat = (typeof TRACK_FORMATS)[number];

/** The track keys and the track files' own flags (--scale is the robot formats': metres per world unit). */
export const TRACK_OPTIONS = {
  track: { type: "string" },
  gap: { type: "string" },
  kmax: { type: "string" },
  ds: { type: "string" },
  resolution: { type: "string" },
  border: { type: "string" },
  "units-per-mm": { type: "string" },
  size: { type: "string" },
  landscape: { type: "boolean" },
  fit: { type: "boolean" },
} as const;

/** Which flags go with which track file. */
const FILE_FLAGS: Record<string, readonly string[]> = {
  labels: ["plot-sheet"],
  "label-height": ["plot-sheet"],
  margin: ["plot-sheet"],
  gutter: ["plot-sheet"],
  ds: ["tum-csv"],
  resolution: ["ros-map"],
  border: ["ros-map"],
  "units-per-mm": ["track-svg"],
  size: ["track-svg"],
  landscape: ["track-svg"],
  fit: ["track-svg"],
};

type Values = Record<string, string | boolean | undefined>;
const textOf = (values: Values, name: string) => (typeof values[name] === "string" ? values[name] : undefined);

export function isTrackFormat(format: string): format is TrackFormat {
  return (TRACK_FORMATS as readonly string[]).includes(format);
}

const RANGE: Record<string, string> = {
  track: "a number, 0 < track ≤ 100000",
  gap: "a number, 0 ≤ gap ≤ 100000",
  kmax: "a number, 0 < kmax ≤ 1000000",
};
const NUMBER = /^[+-]?(\d+(\.\d*)?|\.\d+)(e[-+]?\d+)?$/i;

/**
 * The track keys the flags give, or null without --track.
 * @throws UsageError naming the flag, the value and its range (n, and w + g against the bounds, too)
 */
export function readTrack(values: Values, params: ContourParams): TrackOptions | null {
  const raw: Record<string, string | undefined> = {
    track: textOf(values, "track"),
    gap: textOf(values, "gap"),
    kmax: textOf(values, "kmax"),
  };
  if (raw.track === undefined) {
    for (const key of ["gap", "kmax"]) if (raw[key] !== undefined) throw new UsageError(`--${key} goes with --track W`);
    return null;
  }
  const numbers: Record<string, number> = {};
  for (const [key, text] of Object.entries(raw)) {
    if (text === undefined) continue;
    const v = Number(text.trim());
    if (!NUMBER.test(text.trim()) || !Number.isFinite(v))
      throw new UsageError(`--${key} ${quote(text)} is not a number (allowed: ${RANGE[key]})`);
    numbers[key] = v;
  }
  const options = {
    width: numbers.track,
    ...(numbers.gap === undefined ? {} : { gap: numbers.gap }),
    ...(numbers.kmax === undefined ? {} : { kmax: numbers.kmax }),
  };
  try {
    checkTrackOptions(options);
  } catch {
    const bad = (["track", "gap", "kmax"] as const).find((key) => {
      const v = numbers[key];
      if (v === undefined) return false;
      return key === "gap" ? !(v >= 0 && v <= 100_000) : !(v > 0 && v <= (key === "kmax" ? 1_000_000 : 100_000));
    });
    throw new UsageError(`--${bad} ${quote(raw[bad ?? "track"]!)} is out of range (allowed: ${RANGE[bad ?? "track"]})`);
  }
  const n = params.viaPointCount;
  if (n < TRACK_VIA_POINTS.min || n > TRACK_VIA_POINTS.max)
    throw new UsageError(
      `--n ${n} is not allowed for a track (allowed: ${TRACK_VIA_POINTS.min} to ${TRACK_VIA_POINTS.max} with --track)`,
    );
  const side = Math.min(params.maxX - params.minX, params.maxY - params.minY);
  const gap = options.gap ?? 0;
  if (!(options.width + gap < side)) {
    throw new UsageError(
      `--track ${raw.track}${raw.gap === undefined ? "" : ` --gap ${raw.gap}`} cannot fit: width + gap = ${options.width + gap} must be less than the bounds' smaller side, ${side} (x1 − x0, y1 − y0)`,
    );
  }
  return options;
}

/**
 * generateTrack, its refusal and its "no valid track in 1 000 attempts" as a usage error.
 * @throws UsageError with the core's sentence
 */
export function trackOf(params: ContourParams, seed: string, options: TrackOptions): GeneratedTrack {
  try {
    return generateTrack(params, seed, options);
  } catch (error) {
    if (error instanceof RangeError || error instanceof TypeError) throw new UsageError(error.message);
    throw error;
  }
}

/** A "no valid track" failure, as opposed to a bad value (for --skip-invalid). */
export function isNoTrack(message: string): boolean {
  return message.startsWith("no valid track") && message.includes(`${MAX_ATTEMPTS} attempts`);
}

/** Track-file flags given without their format. */
export function checkTrackFlags(values: Values, format: string, fileTrack = false): void {
  for (const [flag, formats] of Object.entries(FILE_FLAGS)) {
    if (values[flag] !== undefined && !(formats as readonly string[]).includes(format))
      throw new UsageError(`--${flag} goes with --format ${formats.join(" or ")}`);
  }
  if (isTrackFormat(format) && values.track === undefined && !fileTrack)
    throw new UsageError(`--format ${format} is a track's file: give its width, --track W (e.g. --track 20 --gap 10)`);
  if (format === "track-svg" && values.scale !== undefined)
    throw new UsageError("--scale (metres per world unit) is not a page scale: track-svg takes --units-per-mm");
}

/** A flag's number above 0 (or at least 0 with `zero`), undefined when not given. */
export function positive(values: Values, name: string, zero = false): number | undefined {
  const raw = textOf(values, name);
  if (raw === undefined) return undefined;
  const v = Number(raw.trim());
  if (!NUMBER.test(raw.trim()) || !Number.isFinite(v) || !(zero ? v >= 0 : v > 0))
    throw new UsageError(
      `--${name} ${quote(raw)} is not allowed (allowed: a number ${zero ? "of at least 0" : "above 0"})`,
    );
  return v;
}

/** One file of a track's output: a name's suffix and its bytes or text. */
export interface TrackFile {
  suffix: string;
  data: string | Uint8Array;
}

/**
 * A track's file(s) in `format`; ros-map gives the PNG and the YAML, the YAML naming `base`.png.
 * @throws UsageError for options the core refuses, in its sentence
 */
export function trackFiles(generated: TrackLoop, format: TrackFormat, values: Values, base: string): TrackFile[] {
  const scale = positive(values, "scale");
  try {
    switch (format) {
      case "tum-csv":
        return [{ suffix: "", data: toTumCSV(generated, { scale, ds: positive(values, "ds") }) }];
      case "ros-map": {
        const map = toRosMap(generated, {
          scale,
          resolution: positive(values, "resolution"),
          border: positive(values, "border", true),
          image: `${base}.png`,
        });
        return [
          { suffix: ".png", data: map.png },
          { suffix: ".yaml", data: map.yaml },
        ];
      }
      case "track-svg": {
        const size = textOf(values, "size");
        if (values.landscape === true && size === undefined) throw new UsageError("--landscape goes with --size");
        if (values.fit === true && values["units-per-mm"] !== undefined)
          throw new UsageError("--fit and --units-per-mm exclude each other: give one");
        return [
          {
            suffix: "",
            data: toTrackSVG(generated, {
              scale: positive(values, "units-per-mm"),
              ...(size === undefined ? {} : { size: size as PaperSize }),
              ...(values.landscape === true ? { orientation: "landscape" as const } : {}),
              ...(values.fit === true ? { fit: true } : {}),
            }),
          },
        ];
      }
    }
  } catch (error) {
    if (error instanceof UsageError) throw error;
    throw new UsageError(`--format ${format}: ${(error as Error).message}`);
  }
}

/** A track's JSON (the format's `track` object added), for `json` and batch `jsonl`. */
export function trackJSON(generated: GeneratedTrack): string {
  return toTrackJSON(generated);
}

/**
 * The share link's query of a track: the loop's keys, then the format's track keys, then the
 * retimed lap's limits when given (toQuery's order), as the track's JSON's `query` has them.
 */
export function trackQuery(generated: Generated, options: TrackOptions, retime: SpeedProfile | null = null): string {
  const keys =
    options.kmax === undefined
      ? { width: options.width, gap: options.gap ?? 0 }
      : { ...options, gap: options.gap ?? 0 };
  return toQuery(generated.params, generated.seed, generated.edited ? generated.viaPoints : null, {
    track: keys,
    retime: retime?.limits ?? null,
  });
}

/** ros-map's two names from --out: NAME, NAME.png or NAME.yaml give NAME.png and NAME.yaml. */
export function mapBase(out: string): string {
  return out.replace(/\.(png|ya?ml)$/i, "");
}

/** The formats batch writes as one file (two for ros-map) a loop, into a new folder. */
export const FILE_FORMATS = [...DRIVE_FORMATS, ...TRACK_FORMATS] as const;
export type FileFormat = (typeof FILE_FORMATS)[number];

const EXTENSION: Record<Exclude<FileFormat, "ros-map">, string> = {
  "retimed-csv": ".csv",
  "retimed-json": ".json",
  "crazyflie-csv": ".csv",
  "ros-path-yaml": ".yaml",
  "ros-multidof-yaml": ".yaml",
  "tum-raceline": ".csv",
  "tum-csv": ".csv",
  "track-svg": ".svg",
};

export function isFileFormat(format: string): format is FileFormat {
  return (FILE_FORMATS as readonly string[]).includes(format);
}

/** One loop's file(s) in a batch folder: `stem` + each suffix (ros-map: .png and .yaml naming stem.png). */
export function loopFiles(generated: Generated, format: FileFormat, values: Values, stem: string): TrackFile[] {
  if (format === "ros-map") return trackFiles(generated as GeneratedTrack, format, values, stem);
  if (isTrackFormat(format))
    return [{ suffix: EXTENSION[format], data: trackFiles(generated as GeneratedTrack, format, values, stem)[0].data }];
  return [{ suffix: EXTENSION[format], data: driveDocument(generated, format as DriveFormat, values) }];
}
