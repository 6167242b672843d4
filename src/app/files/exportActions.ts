// The panel's export buttons: each reads the loop of the newest document (waiting for it when a
// worker is still generating it) and the settings, and says what went wrong in a message.

import type { Generated } from "../../core/index.ts";
import type { LayerCanvas } from "../../render/index.ts";
import { exportCoefficientCSV, exportPlotterSVG, exportTrajectoryCSV, exportTrajectoryJSON } from "./tableExports.ts";
import { csvLinkLine, exportCSV, exportJSON, exportPNG, exportSVG } from "./exports.ts";
import type { ViewSettings } from "../store/viewSettings.ts";

export interface ExportHost {
  generated(): Generated;
  settings(): Readonly<ViewSettings>;
  /** Runs `then` once the newest document's loop exists (at once when it does). */
  whenSettled(then: () => void): void;
  /** The stacked canvases, drawn at this very moment. */
  canvases(): readonly LayerCanvas[];
  message(text: string): void;
}

export class ExportActions {
  constructor(private readonly host: ExportHost) {}

  private guard(run: (generated: Generated, settings: Readonly<ViewSettings>) => void): void {
    this.host.whenSettled(() => {
      try {
        run(this.host.generated(), this.host.settings());
      } catch (error) {
        this.host.message(`Export failed: ${(error as Error).message}`);
      }
    });
  }

  png(): void {
    const { host } = this;
    exportPNG(host.canvases(), host.generated()).catch((error: Error) => host.message(error.message));
  }

  svg(): void {
    this.guard((g, s) => exportSVG(g, s));
  }

  json(): void {
    this.guard((g) => exportJSON(g));
  }

  csv(): void {
    this.guard((g, s) => exportCSV(g, s));
  }

  trajectoryCSV(): void {
    this.guard((g, s) => exportTrajectoryCSV(g, s.tables, csvLinkLine(g, s)));
  }

  trajectoryJSON(): void {
    this.guard((g, s) => exportTrajectoryJSON(g, s.tables));
  }

  coefficientCSV(): void {
    this.guard((g, s) => exportCoefficientCSV(g, csvLinkLine(g, s)));
  }

  plotterSVG(): void {
    this.guard((g, s) => this.host.message(exportPlotterSVG(g, s.tables)));
  }
}
