// A track's two edges as an SVG for a pen plotter, a laser cutter or a printed mat: the plotter
// page's conventions (plotterSvg.ts: a page in mm whose viewBox is in mm, an Inkscape layer, world
// y up and the page's down), both edges as closed paths from the start pose, at a real scale.

import { trackEdges } from "../track/edges.ts";
import type { TrackLoop } from "../track/handTrack.ts";
import { show } from "../params/show.ts";
import { escapeAttribute } from "../codec/embed.ts";
import { roundedNumber } from "../export/exactNumber.ts";
import { pageSize } from "../export/plotterSvg.ts";
import { checkColour, DECIMALS, ROUNDING, type PaperSize } from "../export/svgParts.ts";
import { checkGeneratedTrack, checkOptionNames, numberOption } from "./common.ts";

/** toTrackSVG's options: the scale or fit, the page, the pen and the layer. */
export interface TrackSVGOptions {
  /** World units per mm (default 1: one unit a millimetre); excludes `fit`. */
  scale?: number;
  /** The page: a paper size or { width, height, unit }; default: the edges' box plus the margin. */
  size?: PaperSize;
  orientation?: "portrait" | "landscape";
  /** Blank space at each side of the page, in mm (default 10). */
  margin?: number;
  /** With `size`: scale the track to fill the page inside the margin. */
  fit?: boolean;
  /** Pen width in mm (default 0.3). */
  strokeWidth?: number;
  /** Largest distance between the drawn paths and the true edges, in mm (default 0.01). */
  tolerance?: number;
  stroke?: string;
  /** The Inkscape layer's label (default "Track edges"). */
  layer?: string;
}

const NAMES = ["scale", "size", "orientation", "margin", "fit", "strokeWidth", "tolerance", "stroke", "layer"];
/** Edge samples at most (each edge). */
const MAX_SAMPLES = 200_000;

function box(points: readonly Float64Array[]): [number, number, number, number] {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const p of points) {
    for (let k = 0; k < p.length; k += 2) {
      x0 = Math.min(x0, p[k]);
      x1 = Math.max(x1, p[k]);
      y0 = Math.min(y0, p[k + 1]);
      y1 = Math.max(y1, p[k + 1]);
    }
  }
  return [x0, y0, x1, y1];
}

/**
 * Both edges of a track as closed paths on a page in mm.
 * @param generated - the result of generateTrack
 * @param options - scale (world units per mm) or fit, size, orientation, margin, strokeWidth, tolerance, stroke, layer
 * @returns the document, ending in a newline
 * @throws TypeError or RangeError naming a bad option, or a track that does not fit the page at that scale
 * @example
 * toTrackSVG(generateTrack({}, "misty-heron-42", { width: 20, gap: 10 }), { scale: 2, size: "A3", orientation: "landscape" });
 */
export function toTrackSVG(generated: TrackLoop, options?: TrackSVGOptions): string {
  const g = checkGeneratedTrack(generated, "toTrackSVG");
  const o = checkOptionNames("toTrackSVG", options, NAMES) as TrackSVGOptions;
  const margin = numberOption("margin", o.margin, 10, 1000, "mm", true);
  const strokeWidth = numberOption("strokeWidth", o.strokeWidth, 0.3, 10, "a pen width in mm");
  const tolerance = numberOption("tolerance", o.tolerance, 0.01, 10, "mm");
  if (!(tolerance > 2 * ROUNDING)) throw new RangeError(`tolerance must be above ${2 * ROUNDING} mm, got ${tolerance}`);
  if (o.fit !== undefined && typeof o.fit !== "boolean")
    throw new TypeError(`fit must be true or false, got ${show(o.fit)}`);
  if (o.fit === true && o.scale !== undefined) throw new TypeError("fit and scale exclude each other: give one");
  if (o.fit === true && o.size === undefined) throw new TypeError("fit needs a page size (size) to fill");
  if (o.orientation !== undefined && o.size === undefined) throw new TypeError("orientation goes with size");
  const layer = o.layer ?? "Track edges";
  if (typeof layer !== "string" || layer.length < 1 || layer.length > 100)
    throw new TypeError(`layer must be a label of 1 to 100 characters, got ${show(layer)}`);
  const stroke = checkColour("stroke", o.stroke, "black");
  const page = o.size === undefined ? null : pageSize(o.size, o.orientation);

  const { track, contour } = g;
  // The edges' box: w/2 beyond the centre line's.
  const b = contour.bounds;
  const half = 0.5 * track.width;
  const bw = b.maxX - b.minX + track.width;
  const bh = b.maxY - b.minY + track.width;
  let unitsPerMM: number;
  if (o.fit === true) {
    unitsPerMM = Math.max(bw / (page![0] - 2 * margin), bh / (page![1] - 2 * margin));
    // A margin of half the page's side leaves 0 mm: units per mm would be Infinity, every point on one spot.
    if (!(unitsPerMM > 0 && Number.isFinite(unitsPerMM)))
      throw new RangeError(`margin ${margin} mm leaves no room on the page`);
  } else unitsPerMM = numberOption("scale", o.scale, 1, Number.MAX_VALUE, "world units per mm");
  const k = 1 / unitsPerMM;

  // Chords within the tolerance: the sagitta of an edge's chord is at most step²·max|κ|/4 (the
  // centre line's step; the outer edge's step is at most twice it, its curvature at most κ).
  const tolWorld = (tolerance - ROUNDING) * unitsPerMM;
  const kmax = track.stats.maxCurvature > 0 ? track.stats.maxCurvature : 1 / contour.length;
  const step = Math.sqrt((4 * tolWorld) / kmax);
  const count = Math.min(MAX_SAMPLES, Math.max(256, Math.ceil(contour.length / step)));
  const edges = trackEdges(contour, track.width, count, track.start.s);
  const [x0, y0, x1, y1] = box([edges.left, edges.right]);
  const wMM = (x1 - x0) * k;
  const hMM = (y1 - y0) * k;
  let W: number;
  let H: number;
  if (page === null) [W, H] = [wMM + 2 * margin, hMM + 2 * margin];
  else {
    [W, H] = page;
    if (wMM > W - 2 * margin + 1e-9 || hMM > H - 2 * margin + 1e-9) {
      throw new RangeError(
        `at scale ${unitsPerMM} world units per mm the track is ${roundedNumber(wMM, 3)} × ${roundedNumber(hMM, 3)} mm, more than the ${roundedNumber(W - 2 * margin, 3)} × ${roundedNumber(H - 2 * margin, 3)} mm inside the margin`,
      );
    }
  }
  const left = (W - wMM) / 2;
  const top = (H - hMM) / 2;
  const mm = (v: number) => roundedNumber(v, DECIMALS);
  const path = (xy: Float64Array) => {
    let d = "";
    for (let q = 0; q < xy.length; q += 2)
      d += `${q === 0 ? "M" : "L"}${mm(left + (xy[q] - x0) * k)} ${mm(top + (y1 - xy[q + 1]) * k)}`;
    return `${d}Z`;
  };
  const style = `fill="none" stroke="${stroke}" stroke-width="${mm(strokeWidth)}" stroke-linecap="round" stroke-linejoin="round"`;
  return `${[
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${mm(W)}mm" height="${mm(H)}mm" viewBox="0 0 ${mm(W)} ${mm(H)}">`,
    `<title>Quintic track: width ${roundedNumber(track.width, 6)}, ${contour.viaPointCount} via points, ${roundedNumber(unitsPerMM, 6)} world units per mm</title>`,
    `<desc>Both edges, w/2 = ${roundedNumber(half, 6)} either side of the centre line, each a closed path from the start pose.</desc>`,
    `<g inkscape:groupmode="layer" inkscape:label="${escapeAttribute(layer)}" id="layer1">`,
    `<path id="left-edge" d="${path(edges.left)}" ${style}/>`,
    `<path id="right-edge" d="${path(edges.right)}" ${style}/>`,
    `</g>`,
    `</svg>`,
  ].join("\n")}\n`;
}
