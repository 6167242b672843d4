// The panel's fields for the table exports and the lap duration, each a number field under the
// panel's one rule (page/numberField.ts): a value out of range becomes the nearest allowed one
// with a sentence naming the range, text that is no number changes nothing (said too), and the
// field shows the value in use.

import type GUI from "lil-gui";
import type { Controller } from "lil-gui";
import type { NumberRule } from "../../core/internal.ts";
import { bindNumberField } from "../page/numberField.ts";
import type { ExportActions } from "../files/exportActions.ts";
import type { Settings } from "../store/settings.ts";
import type { TableSettings, ViewSettings } from "../store/viewSettings.ts";

export interface TableFieldsHost {
  readonly settings: Settings<ViewSettings>;
  /** n·T of the loop shown: the lap duration's default and its range's centre. */
  period(): number;
  message(text: string): void;
  readonly exports: Pick<ExportActions, "trajectoryCSV" | "trajectoryJSON" | "coefficientCSV" | "plotterSVG">;
}

// Core samples up to 10^7 rows, but a file built in a tab holds every row in memory at once
// (about 220 bytes each as CSV): a million rows is about 220 MB, as far as a page should go.
export const TRAJECTORY_ROWS = { label: "rows", min: 1, max: 1_000_000, integer: true } as const;
const MARGIN = { label: "margin (mm)", min: 0, max: 200 } as const;
const STROKE = { label: "pen width (mm)", min: 0.01, max: 10 } as const;

/** The rule for a lap duration on a loop of period n·T (core's range, computed as core does: n·T / 1e9 … n·T · 1e9). */
export function lapRule(period: number): NumberRule {
  return { label: "lap duration (s)", min: period / 1e9, max: period * 1e9 };
}

export class TableFields {
  private readonly fields: TableSettings & { lap: number };
  private readonly controllers: Controller[] = [];

  constructor(
    analysis: GUI,
    exp: GUI,
    private readonly host: TableFieldsHost,
  ) {
    const current = host.settings.current.tables;
    this.fields = { ...current, lap: current.lapDuration ?? host.period() };
    const actions = {
      csv: () => host.exports.trajectoryCSV(),
      json: () => host.exports.trajectoryJSON(),
      coefficients: () => host.exports.coefficientCSV(),
      plotter: () => host.exports.plotterSVG(),
      ownLap: () => this.set({ lapDuration: null }),
    };
    this.number(
      analysis,
      "lap",
      () => lapRule(host.period()),
      (lap) => this.set({ lapDuration: lap }),
    );
    analysis.add(actions, "ownLap").name("lap = n·T");

    const table = exp.addFolder("Trajectory table").close();
    table.add(actions, "csv").name("Export trajectory CSV");
    table.add(actions, "json").name("Export trajectory JSON");
    this.number(
      table,
      "trajectoryRows",
      () => TRAJECTORY_ROWS,
      (trajectoryRows) => this.set({ trajectoryRows }),
    );
    this.controllers.push(
      table
        .add(this.fields, "trajectoryBy", {
          "by time (t evenly spaced)": "time",
          "by arc length (s evenly spaced)": "length",
        })
        .name("rows spaced")
        .onChange((trajectoryBy: TableSettings["trajectoryBy"]) => this.set({ trajectoryBy })),
    );
    exp.add(actions, "coefficients").name("Export coefficients CSV");

    const plotter = exp.addFolder("Plotter SVG").close();
    plotter.add(actions, "plotter").name("Export plotter SVG");
    this.controllers.push(
      plotter
        .add(this.fields, "paper", ["A3", "A4", "A5", "Letter", "Legal"])
        .name("paper")
        .onChange((paper: TableSettings["paper"]) => this.set({ paper })),
      plotter
        .add(this.fields, "orientation", ["portrait", "landscape"])
        .name("orientation")
        .onChange((orientation: TableSettings["orientation"]) => this.set({ orientation })),
    );
    this.number(
      plotter,
      "margin",
      () => MARGIN,
      (margin) => this.set({ margin }),
    );
    this.number(
      plotter,
      "strokeWidth",
      () => STROKE,
      (strokeWidth) => this.set({ strokeWidth }),
    );
    this.number(
      plotter,
      "seam",
      () => ({ label: "seam (arc length s)", min: -1e12, max: 1e12 }),
      (seam) => this.set({ seam }),
    );
  }

  private set(patch: Partial<TableSettings>): void {
    const { settings } = this.host;
    settings.update({ tables: Object.freeze({ ...settings.current.tables, ...patch }) });
    this.refresh();
  }

  private number(
    folder: GUI,
    key: "lap" | "trajectoryRows" | "margin" | "strokeWidth" | "seam",
    rule: () => NumberRule,
    apply: (value: number) => void,
  ): void {
    const c = folder.add(this.fields, key).name(rule().label);
    bindNumberField(c, { rule, current: () => this.kept(key), apply, message: (text) => this.host.message(text) });
    this.controllers.push(c);
  }

  private kept(key: "lap" | "trajectoryRows" | "margin" | "strokeWidth" | "seam"): number {
    const tables = this.host.settings.current.tables;
    return key === "lap" ? (tables.lapDuration ?? this.host.period()) : tables[key];
  }

  /** The fields show the values in use (the lap follows n·T until one is set). */
  refresh(): void {
    const tables = this.host.settings.current.tables;
    Object.assign(this.fields, tables, { lap: tables.lapDuration ?? this.host.period() });
    for (const c of this.controllers) c.updateDisplay();
  }
}
