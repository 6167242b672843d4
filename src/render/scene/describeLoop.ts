// The loop in words, for a screen reader: the paragraph the app's canvas and the widget's image
// both point at. One wording, so a loop reads the same wherever it is shown.

import type { Generated } from "../../core/index.ts";

/** A figure as a sentence says it: one decimal, or three significant digits far from 1. */
function figure(v: number): string {
  if (!Number.isFinite(v)) return String(v);
  return Math.abs(v) >= 1e6 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(2) : String(Number(v.toFixed(1)));
}

/** One paragraph on the loop drawn: seed, via points, length, extent and random points. */
export function describeLoop(generated: Generated): string {
  const { contour, seed, randomPoints, edited } = generated;
  const b = contour.bounds;
  const n = contour.viaPointCount;
  const points = randomPoints.length;
  return [
    `A closed quintic loop from seed “${seed}”${edited ? ", with via points set by hand" : ""},`,
    `traced by a moving point: n = ${n} via point${n === 1 ? "" : "s"}, length L = ${figure(contour.length)},`,
    `bounding box x from ${figure(b.minX)} to ${figure(b.maxX)}, y from ${figure(b.minY)} to ${figure(b.maxY)},`,
    `${points} random point${points === 1 ? "" : "s"}.`,
  ].join(" ");
}
