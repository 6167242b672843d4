// The polyline of an edited loop from the one before the edit: a segment's points depend on that
// segment alone (core's emitSegment), so segments whose coefficients are unchanged are copied
// and only the edited ones are flattened again. The result is what flattenContour would give, to
// the bit; a drag at n = 10 000 then costs two segments instead of the whole loop.

import type { Contour, Polyline } from "../../core/index.ts";
import { contourSegments, emitSegment } from "../../core/internal.ts";

/** Which segments of `next` differ from `previous` (same count and step size): 1 where they do. */
export function changedSegments(previous: Contour, next: Contour): Uint8Array | null {
  const a = contourSegments(previous),
    b = contourSegments(next);
  if (a.count !== b.count || a.stepSize !== b.stepSize) return null;
  const changed = new Uint8Array(a.count);
  for (let i = 0; i < a.count; i++) {
    for (let k = 12 * i; k < 12 * i + 12; k++) {
      if (a.coef[k] !== b.coef[k]) {
        changed[i] = 1;
        break;
      }
    }
  }
  return changed;
}

/**
 * `previous` flattened to `tolerance` (its segment i being points segmentStart[i] + 1 …
 * segmentStart[i + 1]), rebuilt for `contour` where `changed` says; null past `maxPoints`.
 */
export function reflatten(
  previous: Polyline & { readonly segmentStart: Int32Array },
  contour: Contour,
  tolerance: number,
  changed: Uint8Array,
  maxPoints: number,
): Polyline | null {
  const { coef, count: n, stepSize: T } = contourSegments(contour);
  let xy = new Float64Array(2 * previous.count + 256);
  let ts = new Float64Array(previous.count + 128);
  let count = 0;
  let overflow = false;
  const room = (extra: number) => {
    if (count + extra <= ts.length) return;
    const size = Math.max(2 * ts.length, count + extra);
    const biggerXY = new Float64Array(2 * size);
    biggerXY.set(xy.subarray(0, 2 * count));
    xy = biggerXY;
    const biggerT = new Float64Array(size);
    biggerT.set(ts.subarray(0, count));
    ts = biggerT;
  };
  const push = (x: number, y: number, t: number) => {
    if (count >= maxPoints) {
      overflow = true;
      return;
    }
    room(1);
    xy[2 * count] = x;
    xy[2 * count + 1] = y;
    ts[count] = t;
    count++;
  };
  const start = previous.segmentStart;
  if (changed[0]) push(coef[0], coef[6], 0);
  else push(previous.xy[0], previous.xy[1], previous.t[0]);
  for (let i = 0; i < n && !overflow; i++) {
    if (changed[i]) {
      emitSegment(coef, i, T, tolerance, push);
      continue;
    }
    const from = start[i] + 1,
      to = start[i + 1] + 1;
    if (count + (to - from) > maxPoints) return null;
    room(to - from);
    xy.set(previous.xy.subarray(2 * from, 2 * to), 2 * count);
    ts.set(previous.t.subarray(from, to), count);
    count += to - from;
  }
  if (overflow) return null;
  return { xy: xy.subarray(0, 2 * count), t: ts.subarray(0, count), count };
}
