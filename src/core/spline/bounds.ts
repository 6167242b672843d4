// The contour's exact bounding box. It is not the via points' box: a segment can swing past
// both of its ends. Each coordinate's extremes lie at segment ends or where its slope is 0.

import { derivative, rootsInInterval } from "../math/polynomial.ts";
import { coordinatePolynomial, quintic, SEGMENT_STRIDE, type Segments } from "./segments.ts";

/** An axis-aligned box in world units (y up). */
export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** Each segment's own box, 4 numbers a segment (minX, minY, maxX, maxY), for segments from … to − 1. */
export function segmentBoxes(segments: Segments, boxes: Float64Array, from = 0, to = segments.count): Float64Array {
  for (let i = from; i < to; i++) {
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const axis of [0, 1] as const) {
      const poly = coordinatePolynomial(segments, i, axis);
      for (const w of [0, ...rootsInInterval(derivative(poly), 0, 1)]) {
        const v = quintic(segments.coef, i * SEGMENT_STRIDE + axis * 6, w);
        if (axis === 0) {
          minX = Math.min(minX, v);
          maxX = Math.max(maxX, v);
        } else {
          minY = Math.min(minY, v);
          maxY = Math.max(maxY, v);
        }
      }
    }
    boxes[4 * i] = minX;
    boxes[4 * i + 1] = minY;
    boxes[4 * i + 2] = maxX;
    boxes[4 * i + 3] = maxY;
  }
  return boxes;
}

/**
 * The box around every segment's box. Math.min and max treat −0 as below +0, so the result does
 * not depend on the order of the segments: a rebuild that patches a few boxes gets the same bits.
 */
export function unionOfBoxes(boxes: Float64Array): Box {
  const box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let o = 0; o < boxes.length; o += 4) {
    box.minX = Math.min(box.minX, boxes[o]);
    box.minY = Math.min(box.minY, boxes[o + 1]);
    box.maxX = Math.max(box.maxX, boxes[o + 2]);
    box.maxY = Math.max(box.maxY, boxes[o + 3]);
  }
  return box;
}
