// One loop as each output format writes it: pure functions of the core's public API, shared by
// `generate` and the batch workers so that both write the same bits.

import {
  evenlySpacedPoints,
  fileMetadata,
  generate,
  linkComment,
  toCSV,
  toJSON,
  toQuery,
  toSVG,
  type ContourParams,
  type ContourPoint,
  type Generated,
  type SpeedProfile,
  type TrackOptions,
  type ViaPoint,
} from "../core/index.ts";
import { trackJSON, trackOf } from "./trackFormats.ts";

export const GENERATE_FORMATS = ["json", "svg", "csv", "query"] as const;
export const BATCH_FORMATS = ["jsonl", "csv", "svg-dir", "plot-sheet"] as const;
export type GenerateFormat = (typeof GENERATE_FORMATS)[number];
export type BatchFormat = (typeof BATCH_FORMATS)[number];

/** How a loop is written beyond its contour: SVG marks and which points a CSV lists. */
export interface Look {
  /** SVG: the curve only, without via points and random points (the app shows both). */
  plain: boolean;
  /** CSV: this many evenly spaced points instead of the random points; 0: the random points. */
  even: number;
  /** CSV of `generate`: a first line `# quintic-loops: ?seed=…` with the loop's link. */
  comment?: boolean;
}

/** What every loop of a command shares. */
export interface Job {
  params: ContourParams;
  viaPoints: ViaPoint[] | null;
  look: Look;
  /** --track W --gap G --kmax K: every loop a track (generateTrack), or null. */
  track?: TrackOptions | null;
}

export function generateLoop(job: Job, seed: string): Generated {
  if (job.track !== undefined && job.track !== null) return trackOf(job.params, seed, job.track);
  return generate(job.params, seed, job.viaPoints);
}

/** The app's SVG tolerance: within max(0.05, 1e-6 × the loop's size) world units of the curve. */
function svgTolerance(generated: Generated): number {
  const b = generated.contour.bounds;
  return Math.max(0.05, 1e-6 * Math.max(b.maxX - b.minX, b.maxY - b.minY));
}

/** The app's Export SVG, with its default display (via points and random points shown). */
export function svgOf(generated: Generated, look: Look, retime: SpeedProfile | null = null): string {
  return toSVG(generated.contour, {
    tolerance: svgTolerance(generated),
    showViaPoints: !look.plain,
    randomPoints: look.plain ? undefined : generated.randomPoints,
    // The link is the query alone: the command knows no address of the app.
    metadata: fileMetadata(generated, undefined, { retime }),
  });
}

function pointsOf(generated: Generated, look: Look): readonly ContourPoint[] {
  return look.even > 0 ? evenlySpacedPoints(generated.contour, look.even) : generated.randomPoints;
}

/** The app's Export CSV: "x,y,t,s", the random points (or `even` evenly spaced ones). */
export function csvOf(generated: Generated, look: Look): string {
  return toCSV(pointsOf(generated, look));
}

/** The share link's query (the app's Copy link, without the page's address). */
export function queryOf(generated: Generated, retime: SpeedProfile | null = null): string {
  return toQuery(generated.params, generated.seed, generated.edited ? generated.viaPoints : null, {
    retime: retime?.limits ?? null,
  });
}

/** One loop in the format of `generate`; `retime`: its retimed lap, which its file carries (--vmax …). */
export function formatLoop(
  generated: Generated,
  format: GenerateFormat,
  look: Look,
  retime: SpeedProfile | null = null,
): string {
  switch (format) {
    case "json":
      return toJSON(generated, { retime });
    case "svg":
      return svgOf(generated, look, retime);
    case "csv": {
      const comment = look.comment === true ? (linkComment(fileMetadata(generated, undefined, { retime })) ?? "") : "";
      return `${comment}${csvOf(generated, look)}`;
    }
    case "query":
      return `${queryOf(generated, retime)}\n`;
  }
}

/** The header of a batch CSV: the seed, then toCSV's columns. */
export const BATCH_CSV_HEADER = "seed,x,y,t,s\n";

/** A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break. */
export function csvField(value: string): string {
  return /[",\r\n]/.test(value) ? `"${value.replace(/"/g, '""')}"` : value;
}

/** One loop as lines of a batch file: a JSON Lines record, or its CSV rows after the seed. */
export function batchRecord(generated: Generated, format: "jsonl" | "csv", look: Look): string {
  if (format === "jsonl") {
    const document = "track" in generated ? trackJSON(generated as never) : toJSON(generated);
    return `${JSON.stringify(JSON.parse(document))}\n`;
  }
  const rows = csvOf(generated, look);
  const seed = `${csvField(generated.seed)},`;
  let out = "";
  let start = rows.indexOf("\n") + 1; // past toCSV's header
  while (start < rows.length) {
    const end = rows.indexOf("\n", start) + 1;
    out += seed + rows.slice(start, end);
    start = end;
  }
  return out;
}

/** A file name for a seed in an svg-dir: the seed's safe characters (seeds differ in "-i"). */
export function svgFileName(seed: string): string {
  const safe = seed
    .normalize("NFKD")
    .replace(/[^A-Za-z0-9_-]+/g, "_")
    .slice(-120);
  return `${safe}.svg`;
}
