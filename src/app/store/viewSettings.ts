// What the app remembers besides the shared document (store/): view preferences, which are not
// shared and not undone. Playback (t, speed, pacing, playing) is render's Playback.

import { DEFAULT_DISPLAY, type DisplayOptions } from "../../render/index.ts";

export type Framing = "contour" | "viaBox";
export type CsvKind = "random" | "even";
export type NamedPaper = "A3" | "A4" | "A5" | "Letter" | "Legal";

/** What the trajectory table and the plotter SVG are written with. */
export interface TableSettings {
  /** Seconds one lap takes, or null: n·T, the loop's own time. */
  lapDuration: number | null;
  trajectoryRows: number;
  trajectoryBy: "time" | "length";
  paper: NamedPaper;
  orientation: "portrait" | "landscape";
  /** mm at each edge. */
  margin: number;
  /** Pen width in mm. */
  strokeWidth: number;
  /** Arc length where the pen goes down, taken modulo L. */
  seam: number;
}

export interface ViewSettings {
  display: Readonly<DisplayOptions>;
  framing: Framing;
  showPlots: boolean;
  unshifted: boolean;
  csvKind: CsvKind;
  csvCount: number;
  /** The CSV tables begin with a `# quintic-loops: <link>` line (off: the format's tables, header first). */
  csvLink: boolean;
  /** Edit mode: via points are handles. */
  editing: boolean;
  /** The selected via point in edit mode, or null. */
  selected: number | null;
  tables: Readonly<TableSettings>;
}

export function initialViewSettings(): ViewSettings {
  return {
    display: Object.freeze({ ...DEFAULT_DISPLAY }),
    framing: "contour",
    showPlots: true,
    unshifted: false,
    csvKind: "random",
    csvCount: 200,
    csvLink: false,
    editing: false,
    selected: null,
    tables: Object.freeze({
      lapDuration: null,
      trajectoryRows: 1000,
      trajectoryBy: "time",
      paper: "A4",
      orientation: "landscape",
      margin: 15,
      strokeWidth: 0.3,
      seam: 0,
    }),
  };
}
