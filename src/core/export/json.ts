import { checkContour } from "../contourData.ts";
import type { Generated } from "../generate.ts";
import { toQuery } from "../query.ts";

/**
 * The whole generated state as a JSON document: what a share URL means, spelled out. The same
 * seed and parameters give the same text, to the byte, in every engine and release of format 1.
 *
 * @param result - the result of generate (or generatedFromData)
 * @returns the document, indented, ending in a newline
 * @example
 * const text = toJSON(generate({}, "misty-heron-42"));
 * JSON.parse(text).length; // L
 */
export function toJSON(result: Generated): string {
  if (
    result === null ||
    typeof result !== "object" ||
    !Array.isArray(result.randomPoints) ||
    typeof result.seed !== "string"
  ) {
    throw new TypeError("toJSON expects the result of generate(params, seed)");
  }
  try {
    checkContour(result.contour);
  } catch {
    throw new TypeError("toJSON expects the result of generate(params, seed)");
  }
  const { contour } = result;
  const segments = [];
  for (let i = 0; i < contour.viaPointCount; i++) segments.push(contour.segmentCoefficients(i));
  const document = {
    format: "quintic-loops",
    formatVersion: result.formatVersion,
    seed: result.seed,
    query: toQuery(result.params, result.seed),
    params: result.params,
    viaPoints: result.viaPoints,
    segments,
    period: contour.period,
    length: contour.length,
    bounds: contour.bounds,
    randomPoints: result.randomPoints,
  };
  return `${JSON.stringify(document, null, 2)}\n`;
}
