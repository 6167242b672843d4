import type { Contour } from "../contour/contour.ts";
import { flattenContour } from "../sampling/flatten.ts";
import { checkContour } from "../contour/contourData.ts";
import { show } from "../params/show.ts";
import { roundedNumber } from "./exactNumber.ts";
import { svgMetadata } from "./metadata.ts";
import { PHYSICAL_OPTIONS, toPlotterSVG } from "./plotterSvg.ts";
import { checkOptionNames } from "../params/names.ts";
import { checkColour, DECIMALS, ROUNDING, SVG_OPTION_NAMES, type SVGOptions } from "./svgParts.ts";

export type { SVGOptions };

/**
 * The contour as a standalone SVG document, y pointing up as in the seed's figures.
 *
 * @param contour - the contour
 * @param options - tolerance (world units, default 0.05), via and random points, colours, width;
 *   or, with size, plotter output (see SVGOptions)
 * @returns the document, ending in a newline
 * @example
 * const { contour, randomPoints } = generate({}, "misty-heron-42");
 * const svg = toSVG(contour, { showViaPoints: true, randomPoints, width: 400 });
 * const plot = toSVG(contour, { size: "A4", orientation: "landscape", margin: 15, seam: 100 });
 */
export function toSVG(contour: Contour, options: SVGOptions = {}): string {
  checkContour(contour);
  if (options === null || typeof options !== "object")
    throw new TypeError(`options must be an object, got ${show(options)}`);
  checkOptionNames(options, SVG_OPTION_NAMES);
  if (options.size !== undefined) return toPlotterSVG(contour, options);
  for (const name of PHYSICAL_OPTIONS) {
    if (options[name] !== undefined) throw new TypeError(`${name} needs size (plotter output), got size undefined`);
  }
  const tolerance = options.tolerance ?? 0.05;
  if (typeof tolerance !== "number")
    throw new TypeError(`tolerance must be a number of world units, got ${show(tolerance)}`);
  if (!(tolerance > ROUNDING * 2) || !Number.isFinite(tolerance)) {
    throw new RangeError(`tolerance must be a number of world units above ${ROUNDING * 2}, got ${show(tolerance)}`);
  }
  const width = options.width ?? 800;
  if (typeof width !== "number") throw new TypeError(`width must be a number from 16 to 16384, got ${show(width)}`);
  if (!(width >= 16 && width <= 16384)) {
    throw new RangeError(`width must be a number from 16 to 16384, got ${show(width)}`);
  }
  const stroke = checkColour("stroke", options.stroke, "#1d4ed8");
  const background = checkColour("background", options.background, "white");
  const line = flattenContour(contour, tolerance - ROUNDING);

  const b = contour.bounds;
  // A contour of length 0 (docs/format.md: valid) still gets a picture one world unit wide around its point.
  const size = Math.max(b.maxX - b.minX, b.maxY - b.minY) || 1;
  const margin = 0.05 * size;
  const x0 = b.minX - margin;
  const y0 = -(b.maxY + margin); // y flipped: SVG's y points down
  const w = b.maxX - b.minX + 2 * margin;
  const h = b.maxY - b.minY + 2 * margin;
  const f = (v: number) => roundedNumber(v, DECIMALS);
  const dot = 0.006 * size;

  const path: string[] = [];
  for (let k = 0; k < line.count; k++) {
    path.push(`${k === 0 ? "M" : "L"}${f(line.xy[2 * k])} ${f(-line.xy[2 * k + 1])}`);
  }
  const parts = [
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${roundedNumber((width * h) / w, 1)}" viewBox="${f(x0)} ${f(y0)} ${f(w)} ${f(h)}">`,
    `<title>Quintic loop: ${contour.viaPointCount} via points, length ${roundedNumber(contour.length, 3)}</title>`,
    ...(options.metadata === undefined ? [] : [svgMetadata(options.metadata)]),
    `<rect x="${f(x0)}" y="${f(y0)}" width="${f(w)}" height="${f(h)}" fill="${background}"/>`,
    `<path d="${path.join("")}Z" fill="none" stroke="${stroke}" stroke-width="2" vector-effect="non-scaling-stroke" stroke-linejoin="round"/>`,
  ];
  if (options.showViaPoints) {
    parts.push(`<g fill="#111827">`);
    for (const p of contour.viaPoints) parts.push(`<circle cx="${f(p.x)}" cy="${f(-p.y)}" r="${f(dot)}"/>`);
    parts.push(`</g>`);
  }
  const randomPoints = options.randomPoints ?? [];
  if (!Array.isArray(randomPoints))
    throw new TypeError(`randomPoints must be an array of { x, y }, got ${show(randomPoints)}`);
  randomPoints.forEach((p, i) => {
    if (!(Number.isFinite(p?.x) && Number.isFinite(p?.y)))
      throw new TypeError(`randomPoints[${i}] must have finite numbers x and y, got ${show(p)}`);
  });
  if (randomPoints.length > 0) {
    parts.push(`<g fill="#dc2626">`);
    for (const p of randomPoints) parts.push(`<circle cx="${f(p.x)}" cy="${f(-p.y)}" r="${f(dot)}"/>`);
    parts.push(`</g>`);
  }
  parts.push(`</svg>`);
  return `${parts.join("\n")}\n`;
}
