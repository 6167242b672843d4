// Canvas set-up: an offscreen bitmap for a cached part of the picture, and the 2D contexts of
// the three stacked canvases the app and the widget draw on.

import type { ColourQuantity } from "../colour/colourBy.ts";
import type { Scene, ScenePolyline } from "../scene/scene.ts";
import type { DeviceTransform, DirtyBox } from "./polylinePath.ts";

export type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

/** A canvas a layer lives on: on the page, or offscreen. */
export type LayerCanvas = HTMLCanvasElement | OffscreenCanvas;

export interface Layer {
  readonly canvas: LayerCanvas;
  readonly ctx: Ctx2D;
}

/** Stacked canvases of equal size, bottom to top. `curve` is opaque, the others transparent. */
export interface PainterLayers {
  curve: Ctx2D;
  marks: Ctx2D;
  moving: Ctx2D;
}

/** OffscreenCanvas where it exists (every current browser, and workers); a detached <canvas> otherwise. */
export function createLayer(width: number, height: number): Layer {
  const canvas =
    typeof OffscreenCanvas !== "undefined"
      ? new OffscreenCanvas(width, height)
      : Object.assign(document.createElement("canvas"), { width, height });
  const ctx = canvas.getContext("2d") as Ctx2D | null;
  if (ctx === null) throw new Error("no 2D canvas context available");
  return { canvas, ctx };
}

/**
 * The stacked canvases' contexts (bottom to top), or null when the browser gives no 2D context.
 * The bottom one is opaque: it is painted whole anyway, and the browser composites it without
 * blending.
 */
export function findLayerContexts(
  curve: HTMLCanvasElement,
  marks: HTMLCanvasElement,
  moving: HTMLCanvasElement,
): PainterLayers | null {
  const curveCtx = curve.getContext("2d", { alpha: false });
  const marksCtx = marks.getContext("2d", { alpha: true });
  const movingCtx = moving.getContext("2d", { alpha: true });
  return curveCtx && marksCtx && movingCtx ? { curve: curveCtx, marks: marksCtx, moving: movingCtx } : null;
}

/** findLayerContexts for a page that cannot work without them: throws, saying so. */
export function layerContexts(
  curve: HTMLCanvasElement,
  marks: HTMLCanvasElement,
  moving: HTMLCanvasElement,
): PainterLayers {
  const layers = findLayerContexts(curve, marks, moving);
  if (layers === null) throw new Error("this browser gives no 2D canvas context");
  return layers;
}

/** A context to draw marks on, with its size and the world-to-device transform. */
export interface Surface {
  readonly ctx: Ctx2D;
  /** Device pixels. */
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
  /** World to device pixels. */
  readonly toDevice: DeviceTransform;
  /** How the curve is drawn coloured by a quantity (colourRuns.ts); absent: drawn plain. */
  readonly colour?: ColourStroke | undefined;
}

/** Colour-by's strokes (colourRuns.ts's COLOUR_STEPS): a painter step a widget loads when used. */
export interface ColourStroke {
  /** Points from..to, one stroke per colour; `box` grows to cover them. */
  stroke(
    s: Surface,
    scene: Scene,
    line: ScenePolyline,
    from: number,
    to: number,
    by: ColourQuantity,
    box?: DirtyBox,
  ): void;
  /** The colour of the piece leaving point `index`. */
  at(scene: Scene, line: ScenePolyline, by: ColourQuantity, index: number): string;
}
