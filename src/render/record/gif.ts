// An animated GIF through gifenc: one palette for the whole lap (so colours do not flicker
// between frames), holding the theme's own colours exactly (so the curve stays crisp) and the
// rest quantised from a few frames (the antialiased edges, colour-by gradients). Each frame is
// mapped and compressed on its own, one per add(): the recorder yields to the page between. The
// loop's link goes in a comment extension.

import { GIFEncoder, applyPalette, quantize, type Palette } from "gifenc";
import { withGIFComment } from "../../core/internal.ts";
import { gifDelay } from "./plan.ts";
import type { FrameSink, SinkSpec } from "./frameSink.ts";

function hexColour(text: string): number[] | null {
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(text.trim());
  return m === null ? null : [parseInt(m[1], 16), parseInt(m[2], 16), parseInt(m[3], 16)];
}

/** The key colours first (exact, no repeats), then as many quantised ones as fit in 256. */
export function lapPalette(keyColours: readonly string[], sample: Uint8ClampedArray | undefined): Palette {
  const palette: Palette = [];
  const seen = new Set<number>();
  const push = (rgb: number[]) => {
    const key = (rgb[0] << 16) | (rgb[1] << 8) | rgb[2];
    if (seen.has(key) || palette.length >= 256) return;
    seen.add(key);
    palette.push(rgb.slice(0, 3));
  };
  for (const text of keyColours) {
    const rgb = hexColour(text);
    if (rgb !== null) push(rgb);
  }
  if (sample !== undefined && sample.length >= 4) {
    for (const rgb of quantize(sample, 256 - palette.length, { format: "rgb565" })) push(rgb);
  }
  // GIF needs two colours at least.
  for (const fill of [
    [0, 0, 0],
    [255, 255, 255],
  ])
    if (palette.length < 2) push(fill);
  return palette;
}

export function openGIF(spec: SinkSpec): FrameSink {
  const { width, height, plan } = spec;
  const palette = lapPalette(spec.keyColours ?? [], spec.sample);
  const gif = GIFEncoder({ initialCapacity: width * height });
  const scratch = new OffscreenCanvas(width, height);
  const ctx = scratch.getContext("2d", { willReadFrequently: true });
  if (ctx === null) throw new Error("no 2D canvas context available");
  return {
    description: "GIF",
    async add(canvas, k) {
      ctx.drawImage(canvas, 0, 0, width, height);
      const index = applyPalette(ctx.getImageData(0, 0, width, height).data, palette, "rgb565");
      gif.writeFrame(
        index,
        width,
        height,
        k === 0 ? { palette, delay: gifDelay(plan, k), repeat: 0 } : { delay: gifDelay(plan, k) },
      );
    },
    async finish() {
      gif.finish();
      // The loop's link in a comment extension after the palette (gifenc writes none).
      const bytes = spec.comment === undefined ? gif.bytes() : withGIFComment(gif.bytes(), spec.comment);
      return new Blob([bytes], { type: "image/gif" });
    },
    cancel() {},
  };
}
