// Frames of a recording: the picture at any t, drawn off screen at a size of its own, and the
// t values of one lap. Frames are drawn from t alone (never from a clock), so a file does not
// depend on how fast the machine is, and two recordings of the same loop are the same.

import type { Contour, SpeedProfile } from "../../core/index.ts";
import { createLayer, type Layer, type LayerCanvas } from "../frame/layer.ts";
import type { Pacing } from "./pacing.ts";
import { ContourPainter, type Frame } from "../frame/painter.ts";
import type { Viewport } from "../scene/view.ts";

/**
 * The t of frame k = 0…count−1 of one lap from t = 0, spaced as the animation spaces them (even
 * in t; paced by arc length, even in s; retimed, even in the retimed lap's time, as advanceTime
 * moves). Frame `count` would be frame 0 again: a looped file joins seamlessly.
 */
export function lapTimes(
  contour: Contour,
  pacing: Pacing,
  count: number,
  profile: SpeedProfile | null = null,
): Float64Array {
  const times = new Float64Array(Math.max(0, Math.floor(count)));
  const retimed = pacing === "retimed" && profile !== null && contour.length > 0 && profile.length === contour.length;
  const byLength = pacing === "length" && contour.length > 0;
  for (let k = 0; k < times.length; k++) {
    const fraction = k / times.length;
    if (retimed) times[k] = contour.tAtLength(profile.lengthAtTime(fraction * profile.lapTime));
    else times[k] = byLength ? contour.tAtLength(fraction * contour.length) : fraction * contour.period;
  }
  return times;
}

/** The layered painter on offscreen canvases, composited into one picture per frame. */
export class OffscreenFrames {
  private readonly layers: Layer[];
  private readonly out: Layer;
  private readonly painter: ContourPainter;

  /** `viewport`: the picture's CSS size and device pixels per CSS pixel (its pixels: their product). */
  constructor(readonly viewport: Viewport) {
    const width = Math.max(1, Math.round(viewport.width * viewport.dpr));
    const height = Math.max(1, Math.round(viewport.height * viewport.dpr));
    this.layers = [createLayer(width, height), createLayer(width, height), createLayer(width, height)];
    this.out = createLayer(width, height);
    const [curve, marks, moving] = this.layers;
    this.painter = new ContourPainter({ curve: curve.ctx, marks: marks.ctx, moving: moving.ctx });
    this.painter.resize(viewport);
  }

  get width(): number {
    return this.out.canvas.width;
  }

  get height(): number {
    return this.out.canvas.height;
  }

  /** Draws `frame` whole (a large loop's curve too) and returns the composited picture. */
  draw(frame: Frame): LayerCanvas {
    this.painter.draw(frame);
    this.painter.finish();
    const { ctx, canvas } = this.out;
    ctx.globalAlpha = 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    for (const layer of this.layers) ctx.drawImage(layer.canvas, 0, 0);
    return canvas;
  }

  /** The composited picture's pixels (RGBA), as the last draw left it. */
  pixels(): Uint8ClampedArray {
    return this.out.ctx.getImageData(0, 0, this.width, this.height).data;
  }

  /** Forget the cached layers: the next frame is drawn from nothing. */
  reset(): void {
    this.painter.invalidate();
  }
}
