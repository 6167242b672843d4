// The picture as a file: stacked layers composited, bottom first, into one PNG at the layers'
// own (device) resolution, with the loop's link and JSON in its text chunks when given (the
// encoder's bytes are kept; the chunks go in after IHDR). Separate from the painter, which only
// ever draws frames.

import { withPNGMetadata, type FileMetadata } from "../../core/index.ts";
import { createLayer, type LayerCanvas } from "../frame/layer.ts";

/** `layers` bottom to top, all the size of the first; `metadata`: what the file carries (fileMetadata's). */
export async function compositePNG(layers: readonly LayerCanvas[], metadata?: FileMetadata): Promise<Blob> {
  const png = await encodePNG(layers);
  if (metadata === undefined) return png;
  const bytes = withPNGMetadata(new Uint8Array(await png.arrayBuffer()), metadata);
  return new Blob([bytes], { type: "image/png" });
}

async function encodePNG(layers: readonly LayerCanvas[]): Promise<Blob> {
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
