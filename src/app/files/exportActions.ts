// The panel's export buttons: each reads the loop of the newest document (waiting for it when a
// worker is still generating it) and the settings, and says what went wrong in a message.

import type { Generated, SpeedProfile } from "../../core/index.ts";
import type { LayerCanvas } from "../../render/index.ts";
import { exportCoefficientCSV, exportPlotterSVG, exportTrajectoryCSV, exportTrajectoryJSON } from "./tableExports.ts";
import { csvLinkLine, exportCSV, exportJSON, exportPNG, exportSVG } from "./exports.ts";
import type { ViewSettings } from "../store/viewSettings.ts";

export interface ExportHost {
  generated(): Generated;
  /** The retimed lap of `generated` (the Drive's), or null: its files carry the limits. */
  retime(generated: Generated): SpeedProfile | null;
  settings(): Readonly<ViewSettings>;
  /** Runs `then` once the newest document's loop exists (at once when it does). */
  whenSettled(then: () => void): void;
  /** The stacked canvases, drawn at this very moment. */
  canvases(): readonly LayerCanvas[];
  message(text: string): void;
}

export class ExportActions {
  constructor(private readonly host: ExportHost) {}

  private guard(
    run: (generated: Generated, settings: Readonly<ViewSettings>, retime: SpeedProfile | null) => void,
  ): void {
    this.host.whenSettled(() => {
      try {
        const generated = this.host.generated();
        run(generated, this.host.settings(), this.host.retime(generated));
      } catch (error) {
        this.host.message(`Export failed: ${(error as Error).message}`);
      }
    });
  }

  png(): void {
    const { host } = this;
    const generated = host.generated();
    exportPNG(host.canvases(), generated, host.retime(generated)).catch((error: Error) => host.message(error.message));
  }

  svg(): void {
    this.guard((g, s, r) => exportSVG(g, s, r));
  }

  json(): void {
    this.guard((g, _s, r) => exportJSON(g, r));
  }

  csv(): void {
    this.guard((g, s, r) => exportCSV(g, s, r));
  }

  trajectoryCSV(): void {
    this.guard((g, s, r) => exportTrajectoryCSV(g, s.tables, csvLinkLine(g, s, r)));
  }

  trajectoryJSON(): void {
    this.guard((g, s) => exportTrajectoryJSON(g, s.tables));
  }

  coefficientCSV(): void {
    this.guard((g, s, r) => exportCoefficientCSV(g, csvLinkLine(g, s, r)));
  }

  plotterSVG(): void {
    this.guard((g, s, r) => this.host.message(exportPlotterSVG(g, s.tables, r)));
  }
}
