// The orientation of three points, decided exactly: whether c lies left of, right of or on the
// line through a and b. The crossing count's edge tests rest on it, and a sign that rounding
// flipped would count a crossing at a polyline vertex twice or not at all. Plain doubles decide
// when the determinant clears Shewchuk's error bound (almost always); otherwise the determinant
// is summed exactly as an expansion of error-free products.

import { sumExpansion, twoProduct, twoSum } from "./exact.ts";

/** Shewchuk's ccwerrboundA, (3 + 16ε)ε: the rounded determinant is off by at most this times its terms. */
const ERROR_BOUND = (3 + 16 * Number.EPSILON) * Number.EPSILON * 0.5;

const pair = [0, 0];

/** Exact sign of (bx − ax)(cy − ay) − (by − ay)(cx − ax). */
function exactOrientation(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  twoSum(bx, -ax, pair);
  const ux = pair[0],
    uxl = pair[1];
  twoSum(cy, -ay, pair);
  const vy = pair[0],
    vyl = pair[1];
  twoSum(by, -ay, pair);
  const uy = pair[0],
    uyl = pair[1];
  twoSum(cx, -ax, pair);
  const vx = pair[0],
    vxl = pair[1];
  const terms: number[] = [];
  const product = (p: number, q: number, sign: number) => {
    twoProduct(p, q, pair);
    terms.push(sign * pair[0], sign * pair[1]);
  };
  product(ux, vy, 1);
  product(ux, vyl, 1);
  product(uxl, vy, 1);
  product(uxl, vyl, 1);
  product(uy, vx, -1);
  product(uy, vxl, -1);
  product(uyl, vx, -1);
  product(uyl, vxl, -1);
  const e = sumExpansion(terms);
  return e.length === 0 ? 0 : e[e.length - 1] > 0 ? 1 : -1;
}

/**
 * +1 if c lies left of the directed line a → b (counter-clockwise, y up), −1 if right, 0 if on
 * it, exactly.
 */
export function orientation(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const left = (bx - ax) * (cy - ay);
  const right = (by - ay) * (cx - ax);
  const det = left - right;
  const bound = ERROR_BOUND * (Math.abs(left) + Math.abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return exactOrientation(ax, ay, bx, by, cx, cy);
}
