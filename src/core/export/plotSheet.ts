// A plot sheet: k × m loops on one plotter page, each fitted into its own cell (margins and
// gutters in mm) and drawn in its own Inkscape layer named by its seed, starting at its seam as
// the single plotter page does. Each cell is the single page's path (toPlotterSVG at the cell's
// size), moved into place; the metadata holds every loop's link and the sheet's plot time.
// With `labels`, each cell keeps a line at its foot for its seed, written in a single-stroke font
// (strokeFont.ts) as one more path of the layer, so that a plotter draws each letter once.

import type { Generated } from "../build/generate.ts";
import { escapeAttribute } from "../codec/embed.ts";
import { escapeXmlText, META_NAMESPACE, SVG_LINK } from "../codec/fileMeta.ts";
import { show } from "../params/show.ts";
import { roundedNumber } from "./exactNumber.ts";
import { fileMetadata } from "./metadata.ts";
import { pageSize, toPlotterSVG } from "./plotterSvg.ts";
import { AXIDRAW_DEFAULTS, plotTime } from "./plotTime.ts";
import { CAP_UNITS, LINE_UNITS, strokeText } from "./strokeFont.ts";
import { DECIMALS, type PaperSize } from "./svgParts.ts";

/** How a sheet is laid out. */
export interface PlotSheetOptions {
  /** The page (default "A4"), as toSVG's `size`. */
  size?: PaperSize;
  orientation?: "portrait" | "landscape";
  /** Blank space at each edge of the page, mm (default 10). */
  margin?: number;
  /** Space between cells, mm (default 5). */
  gutter?: number;
  /** Cells a row (default: as many as make the cells nearest square). */
  columns?: number;
  /** Pen width, mm (default 0.3). */
  strokeWidth?: number;
  /** Arc length where each loop's path starts (default 0). */
  seam?: number;
  /** A label line under each loop, its seed in single strokes (default false). */
  labels?: boolean;
  /** The labels' cap height, mm (default 2.5); a label wider than its cell is drawn smaller. */
  labelHeight?: number;
}

/** Space between a loop and its label, mm. */
const LABEL_GAP = 1;

/** Most loops on one sheet. */
export const MAX_SHEET_LOOPS = 400;

function checkMM(name: string, value: unknown, fallback: number): number {
  const v = value ?? fallback;
  if (typeof v !== "number" || !(v >= 0) || !Number.isFinite(v)) {
    throw new RangeError(`${name} must be a number of mm from 0, got ${show(v)}`);
  }
  return v;
}

/**
 * k × m loops on one plotter page, a layer per loop named by its seed.
 * @param loops - the results of generate, 1 to 400, in reading order
 * @param options - the page, margin and gutter (mm), columns, pen width, seam
 * @returns the document, ending in a newline
 * @throws TypeError or RangeError naming the option and the value, or when the cells are too small
 */
export function toPlotSheet(loops: readonly Generated[], options: PlotSheetOptions = {}): string {
  if (!Array.isArray(loops) || loops.length < 1 || loops.length > MAX_SHEET_LOOPS) {
    throw new RangeError(`loops must be 1 to ${MAX_SHEET_LOOPS} results of generate, got ${show(loops)}`);
  }
  const [W, H] = pageSize(options.size ?? "A4", options.orientation);
  const margin = checkMM("margin", options.margin, 10);
  const gutter = checkMM("gutter", options.gutter, 5);
  const n = loops.length;
  const innerW = W - 2 * margin;
  const innerH = H - 2 * margin;
  if (!(innerW > 0 && innerH > 0)) {
    const most = show(Math.min(W, H) / 2);
    throw new RangeError(`margin must leave room on the page: below ${most} mm on this page, got ${show(margin)}`);
  }
  const fitted = Math.round(Math.sqrt((n * innerW) / Math.max(innerH, 1e-9)));
  const columns = options.columns ?? Math.min(n, Math.max(1, fitted));
  if (!Number.isInteger(columns) || columns < 1 || columns > n) {
    throw new RangeError(`columns must be a whole number from 1 to ${n} (the loops), got ${show(options.columns)}`);
  }
  const rows = Math.ceil(n / columns);
  const cellW = (innerW - (columns - 1) * gutter) / columns;
  const cellH = (innerH - (rows - 1) * gutter) / rows;
  if (!(cellW > 1 && cellH > 1)) {
    throw new RangeError(
      `${n} loops in ${rows} × ${columns} cells leave cells of ${roundedNumber(cellW, 3)} × ${roundedNumber(cellH, 3)} mm: use a larger page or smaller margin and gutter`,
    );
  }
  const labels = options.labels ?? false;
  if (typeof labels !== "boolean") throw new TypeError(`labels must be true or false, got ${show(labels)}`);
  const capHeight = checkMM("labelHeight", options.labelHeight, 2.5);
  if (labels && !(capHeight > 0)) throw new RangeError(`labelHeight must be above 0 mm, got ${show(capHeight)}`);
  // The label line: descenders included, and the gap above it.
  const labelLine = labels ? (capHeight * LINE_UNITS) / CAP_UNITS + LABEL_GAP : 0;
  const loopH = cellH - labelLine;
  if (labels && !(loopH > 1)) {
    throw new RangeError(
      `cells of ${roundedNumber(cellH, 3)} mm leave no room for a label line of ${roundedNumber(labelLine, 3)} mm: use a smaller labelHeight or fewer rows`,
    );
  }
  const mm = (v: number) => roundedNumber(v, DECIMALS);
  const layers: string[] = [];
  const links: string[] = [];
  const strokes: number[][] = [];
  loops.forEach((g, i) => {
    const cell = toPlotterSVG(g.contour, {
      size: { width: cellW, height: loopH, unit: "mm" },
      margin: 0,
      fit: true,
      strokeWidth: options.strokeWidth,
      seam: options.seam ?? 0,
    });
    const d = /<path d="([^"]*)"/.exec(cell)![1];
    const x = margin + (i % columns) * (cellW + gutter);
    const y = margin + Math.floor(i / columns) * (cellH + gutter);
    const path = /<path [^>]*\/>/.exec(cell)![0].replace(/d="[^"]*"/, `d="${moved(d, x, y, mm)}"`);
    const label = escapeAttribute(g.seed.length <= 100 ? g.seed : `${g.seed.slice(0, 99)}…`);
    strokes.push(points(moved(d, x, y, mm)));
    let text = "";
    if (labels) {
      const written = labelPath(g.seed, x, y + cellH, cellW, capHeight, mm);
      // The loop's pen: the same stroke, width and round ends.
      const pen = path.replace(/^<path d="[^"]*"/, "");
      text = `\n<path id="label${i + 1}" d="${written.d}"${pen}`;
      strokes.push(...written.strokes);
    }
    layers.push(`<g inkscape:groupmode="layer" inkscape:label="${label}" id="layer${i + 1}">\n${path}${text}\n</g>`);
    const link = fileMetadata(g).link;
    if (link !== null) links.push(`<${SVG_LINK}>${escapeXmlText(link)}</${SVG_LINK}>`);
  });
  const t = plotTime(strokes);
  const a = AXIDRAW_DEFAULTS;
  return `${[
    `<?xml version="1.0" encoding="UTF-8"?>`,
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${mm(W)}mm" height="${mm(H)}mm" viewBox="0 0 ${mm(W)} ${mm(H)}">`,
    `<title>Quintic loops: a sheet of ${n}</title>`,
    `<metadata xmlns:ql="${META_NAMESPACE}">`,
    ...links,
    `<ql:plot pen-down-mm="${roundedNumber(t.penDown, 3)}" pen-up-mm="${roundedNumber(t.penUp, 3)}" seconds="${roundedNumber(t.seconds, 1)}" speeds="AxiDraw defaults: pen down ${a.penDownSpeed} mm/s, pen up ${a.penUpSpeed} mm/s, ${a.acceleration} mm/s²"/>`,
    `</metadata>`,
    ...layers,
    `</svg>`,
  ].join("\n")}\n`;
}

/**
 * A label's path: `text` in single strokes, its left end at `x`, its lowest descender at `bottom`
 * (mm), cap height `cap` mm or less so that it fits `width`. The strokes as written, for the plot time.
 */
function labelPath(
  text: string,
  x: number,
  bottom: number,
  width: number,
  cap: number,
  mm: (v: number) => string,
): { d: string; strokes: number[][] } {
  const shown = text.length <= 100 ? text : `${text.slice(0, 99)}…`;
  const { strokes, width: units } = strokeText(shown);
  const unit = Math.min(cap / CAP_UNITS, units > 0 ? width / units : Infinity);
  const top = bottom - LINE_UNITS * unit;
  const parts: string[] = [];
  const written: number[][] = [];
  for (const stroke of strokes) {
    const xy: number[] = [];
    for (let k = 0; k < stroke.length; k += 2) {
      const px = mm(x + stroke[k] * unit);
      const py = mm(top + stroke[k + 1] * unit);
      parts.push(`${k === 0 ? "M" : "L"}${px} ${py}`);
      xy.push(Number(px), Number(py));
    }
    written.push(xy);
  }
  return { d: parts.join(""), strokes: written };
}

/** A path's M/L coordinates moved by (x, y), written again at the page's precision. */
function moved(d: string, x: number, y: number, mm: (v: number) => string): string {
  return d.replace(/([ML])(-?[\d.]+) (-?[\d.]+)/g, (_, c: string, px: string, py: string) => {
    return `${c}${mm(Number(px) + x)} ${mm(Number(py) + y)}`;
  });
}

/** A written path's points, its first again at the end (the Z). */
function points(d: string): number[] {
  const xy: number[] = [];
  for (const m of d.matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)) xy.push(Number(m[1]), Number(m[2]));
  xy.push(xy[0], xy[1]);
  return xy;
}
