// The legend of "colour by": the quantity, the two ends of its range and the colour map between
// them, over the stage. Text only (textContent); the gradient is set through the CSSOM, which a
// strict CSP allows where a style attribute would not be.

import type { Contour, SpeedProfile } from "../../core/index.ts";
import { colourLegend, colourRange, retimedProfileOf, type ColourBy } from "../../render/index.ts";

export class LegendView {
  private shown: { contour: Contour; by: ColourBy; profile: SpeedProfile | null } | null = null;
  private readonly label: HTMLElement;
  private readonly min: HTMLElement;
  private readonly max: HTMLElement;
  private readonly bar: HTMLElement;

  constructor(private readonly root: HTMLElement) {
    const part = (className: string) => {
      const span = document.createElement("span");
      span.className = className;
      return span;
    };
    this.label = part("legend-label");
    this.min = part("legend-end");
    this.bar = part("legend-bar");
    this.max = part("legend-end");
    this.bar.setAttribute("aria-hidden", "true");
    root.replaceChildren(this.label, this.min, this.bar, this.max);
    root.hidden = true;
  }

  update(contour: Contour, by: ColourBy): void {
    // Retimed colours also follow the profile set for the contour (render's setRetimedProfile).
    const profile = by === "retimed" ? retimedProfileOf(contour) : null;
    const same = this.shown !== null && this.shown.contour === contour && this.shown.by === by;
    if (same && this.shown!.profile === profile) return;
    this.shown = { contour, by, profile };
    if (by === "none") {
      this.root.hidden = true;
      return;
    }
    const legend = colourLegend(colourRange(contour, by), by);
    this.label.textContent = `colour: ${legend.label} (${legend.unit})`;
    [this.min.textContent, this.max.textContent] = legend.ends;
    this.bar.style.backgroundImage = legend.gradient;
    this.root.hidden = false;
  }
}
