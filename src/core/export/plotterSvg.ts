// toSVG for a pen plotter: a page of a real size, one closed path with no fill, a pen width in
// mm, in an Inkscape layer. The page is the document's own width and height in mm with a viewBox
// in mm, so that one user unit is one mm: vpype, Inkscape and the AxiDraw software then read the
// page at its true size and never rescale it. World y points up, the page's down: y is flipped.

import type { Contour } from "../contour/contour.ts";
import { flattenContour } from "../sampling/flatten.ts";
import { show } from "../params/show.ts";
import { escapeAttribute } from "../codec/embed.ts";
import { roundedNumber } from "./exactNumber.ts";
import { svgMetadata } from "./metadata.ts";
import { plotTime } from "./plotTime.ts";
import { checkColour, DECIMALS, ROUNDING, type PaperSize, type SVGOptions } from "./svgParts.ts";

export type { PaperSize };

/** Portrait width × height in mm. */
const PAPER: Record<string, readonly [number, number]> = {
  A3: [297, 420],
  A4: [210, 297],
  A5: [148, 210],
  Letter: [215.9, 279.4],
  Legal: [215.9, 355.6],
};

/** The options that only plotter output takes (toSVG refuses them without a size). */
export const PHYSICAL_OPTIONS = ["orientation", "margin", "fit", "scale", "strokeWidth", "seam", "layer"] as const;
/** Options of the screen picture that a plotter page does not draw. */
const SCREEN_OPTIONS = ["showViaPoints", "randomPoints", "background", "width"] as const;

const MAX_PAGE_MM = 10_000;

function checkPositive(name: string, value: unknown, what: string, max = Infinity): number {
  if (typeof value !== "number") throw new TypeError(`${name} must be ${what}, got ${show(value)}`);
  if (!(value > 0 && value <= max)) throw new RangeError(`${name} must be ${what}, got ${value}`);
  return value;
}

/** The page's width and height in mm, turned as asked. */
export function pageSize(size: unknown, orientation: unknown): [number, number] {
  let width: number;
  let height: number;
  const named = Object.keys(PAPER).join(", ");
  if (typeof size === "string") {
    if (!Object.hasOwn(PAPER, size))
      throw new RangeError(`size must be one of ${named} or { width, height, unit }, got ${show(size)}`);
    [width, height] = PAPER[size];
    if (orientation === undefined) orientation = "portrait";
  } else if (size !== null && typeof size === "object") {
    const s = size as Record<string, unknown>;
    if (s.unit !== "mm" && s.unit !== "in") throw new TypeError(`size.unit must be "mm" or "in", got ${show(s.unit)}`);
    const factor = s.unit === "in" ? 25.4 : 1;
    const range = `a positive number of ${s.unit} up to ${MAX_PAGE_MM / factor}`;
    width = checkPositive("size.width", s.width, range, MAX_PAGE_MM / factor) * factor;
    height = checkPositive("size.height", s.height, range, MAX_PAGE_MM / factor) * factor;
  } else {
    throw new TypeError(`size must be one of ${named} or { width, height, unit }, got ${show(size)}`);
  }
  if (orientation !== undefined && orientation !== "portrait" && orientation !== "landscape") {
    throw new TypeError(`orientation must be "portrait" or "landscape", got ${show(orientation)}`);
  }
  const long = Math.max(width, height);
  const short = Math.min(width, height);
  if (orientation === "portrait") return [short, long];
  if (orientation === "landscape") return [long, short];
  return [width, height];
}

/**
 * The plotter page (toSVG with `size`): the loop as one closed path, in mm.
 * @param contour - the contour (checked by toSVG)
 * @param options - size, orientation, margin, fit or scale, strokeWidth, seam, layer, tolerance
 *   (mm, default 0.01), stroke
 * @returns the document, ending in a newline
 */
export function toPlotterSVG(contour: Contour, options: SVGOptions): string {
  for (const name of SCREEN_OPTIONS) {
    if (options[name] !== undefined) throw new TypeError(`${name} is not drawn on a plotter page (size given)`);
  }
  const [W, H] = pageSize(options.size, options.orientation);
  const margin = options.margin ?? 10;
  const halfSide = Math.min(W, H) / 2;
  if (typeof margin !== "number") throw new TypeError(`margin must be a number of mm, got ${show(margin)}`);
  if (!(margin >= 0 && margin < halfSide)) {
    throw new RangeError(
      `margin must be a number of mm from 0 to below ${halfSide} (half the page's short side), got ${margin}`,
    );
  }
  if (options.fit !== undefined && typeof options.fit !== "boolean") {
    throw new TypeError(`fit must be true or false, got ${show(options.fit)}`);
  }
  if (options.fit === true && options.scale !== undefined)
    throw new TypeError("fit and scale exclude each other: give one");
  const strokeWidth = checkPositive(
    "strokeWidth",
    options.strokeWidth ?? 0.3,
    "a pen width in mm above 0, up to 10",
    10,
  );
  const tolerance = options.tolerance ?? 0.01;
  const minTolerance = 2 * ROUNDING;
  if (typeof tolerance !== "number") throw new TypeError(`tolerance must be a number of mm, got ${show(tolerance)}`);
  if (!(tolerance > minTolerance && tolerance <= 10)) {
    throw new RangeError(`tolerance must be a number of mm above ${minTolerance}, up to 10, got ${tolerance}`);
  }
  const layer = options.layer ?? "Quintic loop";
  if (typeof layer !== "string" || layer.length < 1 || layer.length > 100) {
    throw new TypeError(`layer must be a label of 1 to 100 characters, got ${show(layer)}`);
  }
  const stroke = checkColour("stroke", options.stroke, "black");

  const b = contour.bounds;
  const bw = b.maxX - b.minX;
  const bh = b.maxY - b.minY;
  const innerW = W - 2 * margin;
  const innerH = H - 2 * margin;
  // k: mm per world unit.
  let k: number;
  let left: number;
  let top: number;
  if (options.scale !== undefined) {
    const scale = checkPositive(
      "scale",
      options.scale,
      "a positive finite number of world units per mm",
      Number.MAX_VALUE,
    );
    k = 1 / scale;
    if (bw * k > innerW || bh * k > innerH) {
      throw new RangeError(
        `at scale ${scale} the loop is ${roundedNumber(bw * k, 3)} × ${roundedNumber(bh * k, 3)} mm, more than the ${roundedNumber(innerW, 3)} × ${roundedNumber(innerH, 3)} mm inside the margin`,
      );
    }
    left = margin;
    top = margin;
  } else {
    // A loop of length 0 (a point) or a straight one fits along the side it has.
    const kx = bw > 0 ? innerW / bw : Infinity;
    const ky = bh > 0 ? innerH / bh : Infinity;
    k = Math.min(kx, ky);
    if (k === Infinity) k = 1;
    left = margin + (innerW - bw * k) / 2;
    top = margin + (innerH - bh * k) / 2;
  }
  const px = (x: number) => roundedNumber(left + (x - b.minX) * k, DECIMALS);
  const py = (y: number) => roundedNumber(top + (b.maxY - y) * k, DECIMALS);

  // The path from the seam round to it again; Z draws the last chord back to its start.
  const line = flattenContour(contour, (tolerance - ROUNDING) / k);
  const path: string[] = [];
  const last = line.count - 1; // the closing point repeats the first
  let from = 0;
  let t0 = -1;
  if (options.seam !== undefined) {
    if (typeof options.seam !== "number" || !Number.isFinite(options.seam)) {
      throw new TypeError(`seam must be a finite arc length, got ${show(options.seam)}`);
    }
    t0 = contour.tAtLength(options.seam);
    const start = contour.pointAt(t0);
    path.push(`M${px(start.x)} ${py(start.y)}`);
    while (from < last && line.t[from] <= t0) from++;
  }
  for (let j = 0; j < last; j++) {
    const q = (from + j) % last;
    if (line.t[q] === t0) continue; // the seam's own point, already the start
    path.push(`${path.length === 0 ? "M" : "L"}${px(line.xy[2 * q])} ${py(line.xy[2 * q + 1])}`);
  }
  if (path.length === 0) path.push(`M${px(line.xy[0])} ${py(line.xy[1])}`);
  const mm = (v: number) => roundedNumber(v, DECIMALS);
  // The plot time of the path as written (its rounded numbers, Z back to the start).
  const plot = options.metadata === undefined ? undefined : plotTime([writtenPoints(path)]);
  return `${[
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${mm(W)}mm" height="${mm(H)}mm" viewBox="0 0 ${mm(W)} ${mm(H)}">`,
    `<title>Quintic loop: ${contour.viaPointCount} via points, length ${roundedNumber(contour.length, 3)}</title>`,
    ...(options.metadata === undefined ? [] : [svgMetadata(options.metadata, plot)]),
    `<g inkscape:groupmode="layer" inkscape:label="${escapeAttribute(layer)}" id="layer1">`,
    `<path d="${path.join("")}Z" fill="none" stroke="${stroke}" stroke-width="${mm(strokeWidth)}" stroke-linecap="round" stroke-linejoin="round"/>`,
    `</g>`,
    `</svg>`,
  ].join("\n")}\n`;
}

/** The numbers of a path's M/L commands, and its first point again (the Z). */
function writtenPoints(path: readonly string[]): number[] {
  const xy: number[] = [];
  for (const command of path) {
    const space = command.indexOf(" ");
    xy.push(Number(command.slice(1, space)), Number(command.slice(space + 1)));
  }
  xy.push(xy[0], xy[1]);
  return xy;
}
