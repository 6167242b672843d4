// The contour's exact bounding box. It is not the via points' box: a segment can swing past
// both of its ends. Each coordinate's extremes lie at segment ends or where its slope is 0.

import { derivative, rootsInInterval } from "./polynomial.ts";
import { coordinatePolynomial, quintic, SEGMENT_STRIDE, type Segments } from "./segments.ts";

/** An axis-aligned box in world units (y up). */
export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export function curveBounds(segments: Segments): Box {
  const box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0; i < segments.count; i++) {
    for (const axis of [0, 1] as const) {
      const poly = coordinatePolynomial(segments, i, axis);
      for (const w of [0, ...rootsInInterval(derivative(poly), 0, 1)]) {
        const v = quintic(segments.coef, i * SEGMENT_STRIDE + axis * 6, w);
        if (axis === 0) {
          box.minX = Math.min(box.minX, v);
          box.maxX = Math.max(box.maxX, v);
        } else {
          box.minY = Math.min(box.minY, v);
          box.maxY = Math.max(box.maxY, v);
        }
      }
    }
  }
  return box;
}
