// Everything the app remembers. The generator's part (params, seed) is what the URL holds;
// the rest is view and playback preference, not shared.

import { DEFAULT_PARAMS, type ContourParams } from "../core/index.ts";
import { DEFAULT_DISPLAY, SPEED_RANGE, type DisplayOptions, type Pacing } from "../render/index.ts";

export type Framing = "contour" | "viaBox";
export type CsvKind = "random" | "even";

export interface AppState {
  params: ContourParams;
  seed: string;
  playing: boolean;
  /** Laps per LAP_SECONDS. */
  speed: number;
  pacing: Pacing;
  t: number;
  display: DisplayOptions;
  framing: Framing;
  showPlots: boolean;
  unshifted: boolean;
  csvKind: CsvKind;
  csvCount: number;
}

export function initialState(params: ContourParams, seed: string, reducedMotion: boolean): AppState {
  return {
    params: { ...DEFAULT_PARAMS, ...params },
    seed,
    playing: !reducedMotion,
    speed: SPEED_RANGE.default,
    pacing: "time",
    t: 0,
    display: { ...DEFAULT_DISPLAY },
    framing: "contour",
    showPlots: true,
    unshifted: false,
    csvKind: "random",
    csvCount: 200,
  };
}
