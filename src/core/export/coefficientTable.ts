// docs/format.md's coefficient table: c0…c5 of every segment in its local time u ∈ [0, T], the numbers
// segmentCoefficients gives (each within one rounding of exact), as shortest decimals.

import type { Contour } from "../contour/contour.ts";
import { checkContour } from "../contour/contourData.ts";
import { exactNumber } from "./exactNumber.ts";

/** The coefficient table's header line. */
export const COEFFICIENT_CSV_HEADER = "segment,axis,t0,T,c0,c1,c2,c3,c4,c5";

/**
 * The contour's polynomials as CSV (docs/format.md's coefficient table): two rows a segment, axis x then
 * y, t0 = i·T where segment i starts, and c0…c5 of x(u) or y(u) = c0 + c1·u + … + c5·u⁵ for
 * local time u ∈ [0, T], each number the shortest decimal that reads back to the same double.
 *
 * @param contour - the contour
 * @returns the text, header first, ending in a newline
 * @example
 * toCoefficientCSV(contour).split("\n")[1]; // "0,x,0,10,…": segment 0's x(u)
 */
export function toCoefficientCSV(contour: Contour): string {
  checkContour(contour);
  const T = contour.stepSize;
  const lines = [COEFFICIENT_CSV_HEADER];
  for (let i = 0; i < contour.viaPointCount; i++) {
    const c = contour.segmentCoefficients(i);
    const start = `${i},`;
    const times = `,${exactNumber(i * T)},${exactNumber(T)},`;
    lines.push(start + "x" + times + c.x.map(exactNumber).join(","));
    lines.push(start + "y" + times + c.y.map(exactNumber).join(","));
  }
  return `${lines.join("\n")}\n`;
}
