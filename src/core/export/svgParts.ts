// What the two SVG writers share: their options, how coordinates are rounded and which colours pass.

import { show } from "../params/show.ts";
import type { ContourPoint } from "../sampling/points.ts";
import type { FileMetadata } from "../codec/fileMeta.ts";

/** Coordinates are written with 3 decimals. */
export const DECIMALS = 3;
/** Coordinates are rounded to 0.001: at most this far from where they were. */
export const ROUNDING = 0.5e-3 * Math.SQRT2;
const COLOR = /^(#[0-9a-fA-F]{3,8}|[a-zA-Z]{1,20}|(rgb|hsl)a?\([0-9.,%\s]{1,40}\))$/;

/** A CSS colour that cannot break out of an attribute, or the fallback when absent. */
export function checkColour(name: string, value: string | undefined, fallback: string): string {
  if (value === undefined) return fallback;
  if (typeof value !== "string" || !COLOR.test(value)) {
    throw new TypeError(`${name} must be a CSS colour such as "#1d4ed8" or "black", got ${show(value)}`);
  }
  return value;
}

/** A named paper size or a page of its own. */
export type PaperSize = "A3" | "A4" | "A5" | "Letter" | "Legal" | { width: number; height: number; unit: "mm" | "in" };

/**
 * How toSVG draws. With `size`, the document is for a pen plotter (toPlotterSVG's options): sized
 * in mm, one closed path in an Inkscape layer; the other physical options need `size`.
 */
export interface SVGOptions {
  /** Largest distance between the drawn path and the true curve: world units, or mm with `size`. */
  tolerance?: number;
  showViaPoints?: boolean;
  randomPoints?: readonly ContourPoint[];
  stroke?: string;
  background?: string;
  /** Width of the picture in CSS pixels; the height follows the contour's aspect. */
  width?: number;
  /** The page: "A3", "A4", "A5", "Letter", "Legal" or { width, height, unit: "mm" | "in" }. */
  size?: PaperSize;
  /** "portrait" (the default for named sizes) or "landscape". */
  orientation?: "portrait" | "landscape";
  /** Space left blank at each edge of the page, in mm (default 10). */
  margin?: number;
  /** Scale and centre the loop into the page inside the margin (the default, unless `scale`). */
  fit?: boolean;
  /** World units per mm instead of fitting: the box's top-left corner at the margin's. */
  scale?: number;
  /** Pen width in mm (default 0.3). */
  strokeWidth?: number;
  /** Arc length where the path starts (the pen goes down there), taken modulo L; default 0. */
  seam?: number;
  /** The Inkscape layer's label (default "Quintic loop"). */
  layer?: string;
  /** The loop's share link and JSON (fileMetadata's), written in a <metadata> element. */
  metadata?: FileMetadata;
}

/** Every option's name (both kinds of picture): a key not here is refused, since it would be ignored. */
export const SVG_OPTION_NAMES: readonly string[] = Object.keys({
  tolerance: true,
  showViaPoints: true,
  randomPoints: true,
  stroke: true,
  background: true,
  width: true,
  size: true,
  orientation: true,
  margin: true,
  fit: true,
  scale: true,
  strokeWidth: true,
  seam: true,
  layer: true,
  metadata: true,
} satisfies Record<keyof SVGOptions, true>);
