// The exports for real work: the trajectory table (CSV, JSON), the coefficient table and the
// plotter SVG. Each reads the current result and the table settings; none changes state. Large
// tables are written a chunk at a time into the file, never as one string.

import {
  toCoefficientCSV,
  toSVG,
  trajectoryCSVChunks,
  trajectoryJSONChunks,
  type Generated,
  type TrajectoryOptions,
} from "../../core/index.ts";
import { fileBase, saveBlob, saveText } from "./download.ts";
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

export function exportTrajectoryCSV(generated: Generated, tables: TableSettings): void {
  const chunks = [...trajectoryCSVChunks(generated.contour, trajectoryOptions(generated, tables))];
  saveBlob(tableName(generated, tables, "csv"), new Blob(chunks, { type: "text/csv" }));
}

export function exportTrajectoryJSON(generated: Generated, tables: TableSettings): void {
  const chunks = [...trajectoryJSONChunks(generated, trajectoryOptions(generated, tables))];
  saveBlob(tableName(generated, tables, "json"), new Blob(chunks, { type: "application/json" }));
}

export function exportCoefficientCSV(generated: Generated): void {
  saveText(`${fileBase(generated.seed)}-coefficients.csv`, toCoefficientCSV(generated.contour), "text/csv");
}

export function exportPlotterSVG(generated: Generated, tables: TableSettings): void {
  const svg = toSVG(generated.contour, {
    size: tables.paper,
    orientation: tables.orientation,
    margin: tables.margin,
    fit: true,
    strokeWidth: tables.strokeWidth,
    seam: tables.seam,
  });
  const name = `${fileBase(generated.seed)}-${tables.paper}-${tables.orientation}.svg`;
  saveText(name, svg, "image/svg+xml");
}
