// The exports for real work: the trajectory table (CSV, JSON), the coefficient table and the
// plotter SVG. Each reads the current result and the table settings; none changes state. Large
// tables are written a chunk at a time into the file, never as one string.

import {
  toCoefficientCSV,
  toSVG,
  trajectoryCSVChunks,
  trajectoryJSONChunks,
  type Generated,
  type SpeedProfile,
  type TrajectoryOptions,
} from "../../core/index.ts";
import { fileBase, saveBlob, saveText } from "./download.ts";
import { metadataOf } from "./exports.ts";
import { readPlotTime } from "../../core/internal.ts";
import type { TableSettings } from "../store/viewSettings.ts";

/** The lap's time in seconds: the one set, else n·T. */
export function lapDuration(generated: Generated, tables: Pick<TableSettings, "lapDuration">): number {
  return tables.lapDuration ?? generated.contour.period;
}

function trajectoryOptions(generated: Generated, tables: TableSettings): TrajectoryOptions {
  return { count: tables.trajectoryRows, by: tables.trajectoryBy, duration: lapDuration(generated, tables) };
}

function tableName(generated: Generated, tables: TableSettings, ext: string): string {
  return `${fileBase(generated.seed)}-trajectory-${tables.trajectoryRows}-by-${tables.trajectoryBy}.${ext}`;
}

/** `firstLine`: the `# quintic-loops: <link>` line when "CSV with link" is on (exports.ts' csvLinkLine). */
export function exportTrajectoryCSV(generated: Generated, tables: TableSettings, firstLine = ""): void {
  const chunks = [firstLine, ...trajectoryCSVChunks(generated.contour, trajectoryOptions(generated, tables))];
  saveBlob(tableName(generated, tables, "csv"), new Blob(chunks, { type: "text/csv" }));
}

export function exportTrajectoryJSON(generated: Generated, tables: TableSettings): void {
  const chunks = [...trajectoryJSONChunks(generated, trajectoryOptions(generated, tables))];
  saveBlob(tableName(generated, tables, "json"), new Blob(chunks, { type: "application/json" }));
}

export function exportCoefficientCSV(generated: Generated, firstLine = ""): void {
  const table = firstLine + toCoefficientCSV(generated.contour);
  saveText(`${fileBase(generated.seed)}-coefficients.csv`, table, "text/csv");
}

/** A plot time in words: "pen down 1.23 m, pen up 0.41 m, about 2 min 5 s at the AxiDraw's defaults". */
export function plotTimeWords(time: { penDown: number; penUp: number; seconds: number }): string {
  const m = (mm: number) => `${(mm / 1000).toFixed(2)} m`;
  const s = Math.round(time.seconds);
  const clock = s >= 60 ? `${Math.floor(s / 60)} min ${s % 60} s` : `${s} s`;
  return `pen down ${m(time.penDown)}, pen up ${m(time.penUp)}, about ${clock} at the AxiDraw's defaults`;
}

/** Saves the plotter page; returns its plot time in words (written in its metadata too). */
export function exportPlotterSVG(generated: Generated, tables: TableSettings, retime: SpeedProfile | null): string {
  const svg = toSVG(generated.contour, {
    size: tables.paper,
    orientation: tables.orientation,
    margin: tables.margin,
    fit: true,
    strokeWidth: tables.strokeWidth,
    seam: tables.seam,
    metadata: metadataOf(generated, retime),
  });
  const name = `${fileBase(generated.seed)}-${tables.paper}-${tables.orientation}.svg`;
  saveText(name, svg, "image/svg+xml");
  const time = readPlotTime(svg);
  return `Saved ${name}${time === null ? "" : `: ${plotTimeWords(time)}`}`;
}
