// How the still marks are drawn for this view: thinned where they are denser than the pixels can
// show. 10 000 via-point rings or 100 000 red dots at a view that fits the loop paint a solid
// block over the curve; the same marks zoomed in are a few dozen and deserve their full size.
// Density is what is on screen: the marks inside the canvas and the box they span there, so a
// zoom brings the numbers, the rings and the opaque dots back.

import type { DeviceTransform } from "./polylinePath.ts";

/** How the via points and the random points are drawn; radii in CSS px. */
export interface MarkStyle {
  /** The via points' numbers (when the display shows them). */
  readonly labels: boolean;
  readonly viaRadius: number;
  /** Rings (a hollow circle) when true, else filled dots. */
  readonly viaRings: boolean;
  readonly viaAlpha: number;
  readonly dotAlpha: number;
  /** The random points' radius when they are round (up to ROUND_DOTS of them). */
  readonly dotRadius: number;
}

/** As drawn when nothing is crowded. */
export const FULL_MARKS: MarkStyle = Object.freeze({
  labels: true,
  viaRadius: 4,
  viaRings: true,
  viaAlpha: 1,
  dotAlpha: 1,
  dotRadius: 3.5,
});

/** Up to this many marks in view never crowd anything: drawn full. */
const FEW = 50;
/** Typical CSS px between marks below which labels overlap (a number is about 7 × 11 px). */
const LABEL_SPACING = 24;
/** Below this spacing a ring of radius 4 touches its neighbours: rings shrink. */
const RING_SPACING = 16;
/** Below this spacing marks cover most of the curve: they go translucent. */
const CROWDED_SPACING = 8;
const CROWDED_ALPHA = { via: 0.45, dots: 0.35 } as const;

/**
 * Typical CSS px between the points of `xy` that fall inside the canvas: √(area of the box they
 * span on screen / their count). Infinity for FEW or fewer.
 */
export function screenSpacing(xy: Float64Array, toDevice: DeviceTransform, w: number, h: number, dpr: number): number {
  const [a, d, e, f] = toDevice;
  let count = 0,
    x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (let k = 0; k + 1 < xy.length; k += 2) {
    const x = a * xy[k] + e,
      y = d * xy[k + 1] + f;
    if (!(x >= 0 && y >= 0 && x <= w && y <= h)) continue;
    count++;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  if (count <= FEW) return Infinity;
  const area = (Math.max(x1 - x0, dpr) * Math.max(y1 - y0, dpr)) / (dpr * dpr);
  return Math.sqrt(area / count);
}

/** The style for via points and random points at these on-screen spacings (CSS px). */
export function markStyleFor(viaSpacing: number, dotSpacing: number): MarkStyle {
  if (viaSpacing >= LABEL_SPACING && dotSpacing >= CROWDED_SPACING * 1.25) return FULL_MARKS;
  const viaRadius = viaSpacing >= RING_SPACING ? 4 : Math.max(1, viaSpacing / 4);
  return {
    labels: viaSpacing >= LABEL_SPACING,
    viaRadius,
    viaRings: viaRadius >= 3,
    viaAlpha: viaSpacing >= CROWDED_SPACING ? 1 : CROWDED_ALPHA.via,
    dotAlpha: dotSpacing >= CROWDED_SPACING ? 1 : CROWDED_ALPHA.dots,
    dotRadius: dotSpacing >= CROWDED_SPACING * 1.25 ? 3.5 : Math.max(1, dotSpacing / 3),
  };
}
