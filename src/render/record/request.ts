// What a recording is made from: the loop and how it is shown at the moment Record is pressed.
// Taken once, so that changing the panel during a recording does not change the file.

import type { Box, SpeedProfile } from "../../core/index.ts";
import type { DisplayOptions } from "../scene/options.ts";
import type { Pacing } from "../time/pacing.ts";
import type { Scene } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";
import type { View, Viewport } from "../scene/view.ts";
import type { RecordFps, RecordSize } from "./plan.ts";

export interface RecordRequest {
  scene: Scene;
  /** The view on screen and the screen's viewport (CSS px, dpr). */
  view: View;
  viewport: Viewport;
  /** What a fitted view frames: the loop's box, or the via-point box (the Display "frame" choice). */
  box: Box;
  options: Readonly<DisplayOptions>;
  theme: Theme;
  speed: number;
  pacing: Pacing;
  /**
   * The retimed lap shown (the Drive's), or null: "retimed" pacing spaces the frames by its time,
   * and the file's link and JSON carry its limits.
   */
  profile?: SpeedProfile | null;
  size: RecordSize;
  fps: RecordFps;
  /** The app's address for the share link the file carries (location.href); absent: the query alone. */
  linkBase?: string;
}
