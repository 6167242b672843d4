// An offscreen bitmap for a cached part of the picture. OffscreenCanvas where it exists (every
// current browser, and workers); a detached <canvas> otherwise.

export type Ctx2D = CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;

export interface Layer {
  readonly canvas: OffscreenCanvas | HTMLCanvasElement;
  readonly ctx: Ctx2D;
}

export function createLayer(width: number, height: number): Layer {
  const canvas =
    typeof OffscreenCanvas !== "undefined"
      ? new OffscreenCanvas(width, height)
      : Object.assign(document.createElement("canvas"), { width, height });
  const ctx = canvas.getContext("2d") as Ctx2D | null;
  if (ctx === null) throw new Error("no 2D canvas context available");
  return { canvas, ctx };
}

/** Same layer if the size fits, else a new one. Cleared either way. */
export function sizedLayer(layer: Layer | null, width: number, height: number): Layer {
  if (layer && layer.canvas.width === width && layer.canvas.height === height) {
    layer.ctx.setTransform(1, 0, 0, 1, 0, 0);
    layer.ctx.clearRect(0, 0, width, height);
    return layer;
  }
  return createLayer(width, height);
}
