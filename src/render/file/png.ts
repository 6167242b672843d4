// The picture as a file: stacked layers composited, bottom first, into one PNG at the layers'
// own (device) resolution. Separate from the painter, which only ever draws frames.

import { createLayer, type LayerCanvas } from "../frame/layer.ts";

/** `layers` bottom to top, all the size of the first. */
export async function compositePNG(layers: readonly LayerCanvas[]): Promise<Blob> {
  if (layers.length === 0) throw new Error("no layers to save as PNG");
  const { width, height } = layers[0];
  const out = createLayer(width, height);
  for (const layer of layers) out.ctx.drawImage(layer, 0, 0);
  const canvas = out.canvas;
  if ("convertToBlob" in canvas) return canvas.convertToBlob({ type: "image/png" });
  return new Promise((resolve, reject) =>
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error("PNG encoding failed"))), "image/png"),
  );
}
