// The colour-by legend in the widget's corner: the quantity, the ends of its range and the
// colour map between them. Render describes it (colourLegend); this only puts the text in, as
// textContent, and the gradient comes from the stylesheet, so nothing here needs inline styles.
// Its figures come with colour-by's code (features/colour.ts): until it is in, the legend is hidden.

import type { Contour } from "../core/index.ts";
import type { ColourBy } from "../render/index.ts";
import { COLOUR } from "./lazy.ts";

/** Below this size (CSS pixels) the legend would cover the loop: it is hidden. */
export const LEGEND_MIN_WIDTH = 200;
export const LEGEND_MIN_HEIGHT = 150;
/** What the legend takes from the top of the frame, for fitting the loop below it. */
export const LEGEND_HEIGHT = 22;

function span(className: string): HTMLSpanElement {
  const el = document.createElement("span");
  el.className = className;
  return el;
}

export class Legend {
  readonly element: HTMLDivElement;
  private readonly label = span("legend-label");
  private readonly min = span("legend-min");
  private readonly bar = span("legend-bar");
  private readonly max = span("legend-max");
  private shownFor: { contour: Contour; by: ColourBy } | null = null;

  constructor() {
    this.element = document.createElement("div");
    this.element.className = "legend";
    this.element.setAttribute("part", "legend");
    this.element.hidden = true;
    this.bar.setAttribute("aria-hidden", "true");
    this.element.append(this.label, this.min, this.bar, this.max);
  }

  /** Whether a legend for `by` fits a frame of this size. */
  static fits(by: ColourBy, width: number, height: number): boolean {
    return by !== "none" && width >= LEGEND_MIN_WIDTH && height >= LEGEND_MIN_HEIGHT;
  }

  /** Shows the legend of `contour` coloured `by`, or hides it (none, no contour, or too small a frame). */
  show(contour: Contour | null, by: ColourBy, width: number, height: number): void {
    const code = COLOUR.module;
    const visible = contour !== null && code !== null && Legend.fits(by, width, height);
    this.element.hidden = !visible;
    if (!visible || by === "none") return;
    if (this.shownFor?.contour === contour && this.shownFor.by === by) return;
    const legend = code.colourLegend(code.colourRange(contour, by), by);
    this.label.textContent = legend.label;
    [this.min.textContent, this.max.textContent] = legend.ends;
    this.element.title = `${legend.label} (${legend.unit}): ${this.min.textContent} to ${this.max.textContent}`;
    this.shownFor = { contour, by };
  }
}
