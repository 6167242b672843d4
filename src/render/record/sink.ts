// The one narrow interface every recording format sits behind: frames go in one at a time, a
// file comes out. Each format is a module of its own, loaded only when it is used.

import type { LayerCanvas } from "../layer.ts";
import type { FramePlan, RecordFormat } from "./plan.ts";

export interface SinkSpec {
  /** Device pixels (even). */
  width: number;
  height: number;
  plan: FramePlan;
  /** RGBA pixels of a few frames of the lap, for a format that keeps one palette (GIF). */
  sample?: Uint8ClampedArray;
  /** Colours ("#rrggbb") the palette must hold exactly: the curve's, the marks', the background. */
  keyColours?: readonly string[];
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

/** The sink for `format` at `spec`, or an Error saying why this browser cannot make one. */
export async function openSink(format: RecordFormat, spec: SinkSpec): Promise<FrameSink> {
  switch (format) {
    case "webm": {
      const { openWebM } = await import("./webm.ts");
      return openWebM(spec);
    }
    case "mp4": {
      const { openMP4 } = await import("./mp4.ts");
      return openMP4(spec);
    }
    case "gif": {
      const { openGIF } = await import("./gif.ts");
      return openGIF(spec);
    }
  }
}
