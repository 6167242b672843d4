// What the app remembers besides the shared document (store/): view preferences, which are not
// shared and not undone. Playback (t, speed, pacing, playing) is render's Playback.

import { DEFAULT_DISPLAY, type DisplayOptions } from "../render/index.ts";

export type Framing = "contour" | "viaBox";
export type CsvKind = "random" | "even";

export interface ViewSettings {
  display: Readonly<DisplayOptions>;
  framing: Framing;
  showPlots: boolean;
  unshifted: boolean;
  csvKind: CsvKind;
  csvCount: number;
  /** Edit mode: via points are handles. */
  editing: boolean;
  /** The selected via point in edit mode, or null. */
  selected: number | null;
}

export function initialViewSettings(): ViewSettings {
  return {
    display: Object.freeze({ ...DEFAULT_DISPLAY }),
    framing: "contour",
    showPlots: true,
    unshifted: false,
    csvKind: "random",
    csvCount: 200,
    editing: false,
    selected: null,
  };
}
