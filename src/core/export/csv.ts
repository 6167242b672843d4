import { show } from "../params/show.ts";
import type { ContourPoint } from "../sampling/points.ts";
import { exactNumber } from "./exactNumber.ts";

/**
 * Points as CSV: the header "x,y,t,s" and one row a point, every number exact.
 * @param points - e.g. randomPoints or evenlySpacedPoints
 * @returns the text, ending in a newline
 */
export function toCSV(points: readonly ContourPoint[]): string {
  if (!Array.isArray(points)) throw new TypeError(`points must be an array of { x, y, t, s }, got ${show(points)}`);
  const rows = ["x,y,t,s"];
  points.forEach((p, i) => {
    const values = [p?.x, p?.y, p?.t, p?.s];
    if (!values.every((v) => typeof v === "number" && Number.isFinite(v))) {
      throw new TypeError(`points[${i}] must have finite numbers x, y, t and s, got ${show(p)}`);
    }
    rows.push(values.map((v) => exactNumber(v as number)).join(","));
  });
  return `${rows.join("\n")}\n`;
}
