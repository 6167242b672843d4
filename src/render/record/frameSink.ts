// The one narrow interface every recording format sits behind: frames go in one at a time, a
// file comes out. Its own module, so the formats and the opener (sink.ts) share it without a circle.

import type { LayerCanvas } from "../frame/layer.ts";
import type { FramePlan } from "./plan.ts";

export interface SinkSpec {
  /** Device pixels (even). */
  width: number;
  height: number;
  plan: FramePlan;
  /** RGBA pixels of a few frames of the lap, for a format that keeps one palette (GIF). */
  sample?: Uint8ClampedArray;
  /** Colours ("#rrggbb") the palette must hold exactly: the curve's, the marks', the background. */
  keyColours?: readonly string[];
  /** What the file carries to lead back to its loop (its share link, or its JSON): title and comment tags. */
  comment?: string;
}

export interface FrameSink {
  /** What the file is, for messages ("WebM, VP9"). */
  readonly description: string;
  /** Frame k (0, 1, 2, … in order), drawn on `canvas`; resolves when the sink can take the next. */
  add(canvas: LayerCanvas, k: number): Promise<void>;
  /** Every frame is in: the file. */
  finish(): Promise<Blob>;
  /** Drops everything; nothing is written. */
  cancel(): void;
}
