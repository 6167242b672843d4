// Viridis, matplotlib's perceptual colour map: lightness rises steadily from one end to the other,
// so a colour reads as a value, in greyscale and for the common colour-vision deficiencies too.
// 18 of matplotlib's 256 entries (every 15th, both ends included) linearly interpolated stay within
// 5/255 of the full table, which no eye tells apart on a thin line.

import { VIRIDIS_STOPS } from "./gradient.ts";

export { VIRIDIS_GRADIENT, VIRIDIS_STOP_COLOURS, VIRIDIS_STOPS } from "./gradient.ts";

const LAST = VIRIDIS_STOPS.length - 1;

/**
 * Writes viridis at u (clamped to [0, 1]; NaN reads as 0.5, the middle) as r, g, b bytes into
 * out[offset …]: no allocation, for filling tables.
 */
export function writeViridis(u: number, out: Uint8Array | Uint8ClampedArray, offset: number): void {
  const x = (u >= 0 ? (u <= 1 ? u : 1) : u < 0 ? 0 : 0.5) * LAST;
  const k = Math.min(LAST - 1, Math.floor(x));
  const f = x - k;
  const a = VIRIDIS_STOPS[k],
    b = VIRIDIS_STOPS[k + 1];
  for (let channel = 0; channel < 3; channel++) {
    const shift = 16 - 8 * channel;
    const ca = (a >> shift) & 255,
      cb = (b >> shift) & 255;
    out[offset + channel] = Math.round(ca + (cb - ca) * f);
  }
}

const hex2 = (v: number) => v.toString(16).padStart(2, "0");
const scratch = new Uint8Array(3);

/** Viridis at u as a CSS colour "#rrggbb" (allocates a string: for tables and legends, not per sample). */
export function viridis(u: number): string {
  writeViridis(u, scratch, 0);
  return `#${hex2(scratch[0])}${hex2(scratch[1])}${hex2(scratch[2])}`;
}

/** How many colours a coloured loop is drawn in: one stroke each, whatever the polyline's length. */
export const COLOUR_BUCKETS = 64;

/** The bucket colours, bucket b showing u = b / (COLOUR_BUCKETS − 1): made once, shared by every frame. */
export const BUCKET_COLOURS: readonly string[] = Object.freeze(
  Array.from({ length: COLOUR_BUCKETS }, (_, b) => viridis(b / (COLOUR_BUCKETS - 1))),
);

/** The bucket of value v in min…max (clamped; NaN and an empty range give the middle one). */
export function bucketOf(v: number, min: number, max: number): number {
  const span = max - min;
  const u = span > 0 ? (v - min) / span : 0.5;
  if (!(u >= 0)) return u < 0 ? 0 : COLOUR_BUCKETS >> 1;
  return u >= 1 ? COLOUR_BUCKETS - 1 : Math.round(u * (COLOUR_BUCKETS - 1));
}
