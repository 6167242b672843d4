// c0…c5 of x and y for every segment, as in the seed's worked example. Rows are rendered only
// where the scroll box shows them: 10^4 segments make 2·10^4 rows.

import type { Contour } from "../../core/index.ts";
import { scrollTable } from "../page/scrollTable.ts";

const ROW_HEIGHT = 18;
const OVERSCAN = 8;
const COLUMNS = ["seg", "", "c0", "c1", "c2", "c3", "c4", "c5"];

function formatCoefficient(v: number): string {
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e6 || a < 1e-4 ? v.toExponential(4) : String(Number(v.toPrecision(6)));
}

export class CoefficientTable {
  private contour: Contour | null = null;
  private readonly scroller: HTMLDivElement;
  private readonly spacer: HTMLDivElement;
  private readonly rows: HTMLDivElement;
  private readonly summary: HTMLParagraphElement;
  private shown = "";

  constructor(root: HTMLElement) {
    ({
      summary: this.summary,
      scroller: this.scroller,
      spacer: this.spacer,
      rows: this.rows,
    } = scrollTable(root, "coef-row", COLUMNS));
    this.scroller.addEventListener("scroll", () => this.render());
  }

  setContour(contour: Contour): void {
    this.contour = contour;
    this.shown = "";
    this.summary.textContent = `${contour.viaPointCount} segments, T = ${contour.stepSize}, lap n·T = ${contour.period}, length L = ${contour.length.toFixed(3)}`;
    this.spacer.style.height = `${2 * contour.viaPointCount * ROW_HEIGHT}px`;
    // Closed (as on load): the rows wait for the box to open (its toggle renders them), so a
    // new loop costs no rows nobody sees and no layout read.
    if (this.isOpen()) this.render();
  }

  private isOpen(): boolean {
    const details = this.scroller.closest("details");
    return details === null || details.open;
  }

  /** Render the rows in view; call after the box becomes visible too. */
  render(): void {
    const contour = this.contour;
    if (!contour) return;
    const total = 2 * contour.viaPointCount;
    const height = this.scroller.clientHeight || 200;
    const first = Math.max(0, Math.floor(this.scroller.scrollTop / ROW_HEIGHT) - OVERSCAN);
    const last = Math.min(total, Math.ceil((this.scroller.scrollTop + height) / ROW_HEIGHT) + OVERSCAN);
    const key = `${first}-${last}`;
    if (key === this.shown) return;
    this.shown = key;
    const fragment = document.createDocumentFragment();
    for (let r = first; r < last; r++) {
      const segment = r >> 1;
      const axis = r & 1 ? "y" : "x";
      const c = contour.segmentCoefficients(segment)[axis];
      const row = document.createElement("div");
      row.className = axis === "x" ? "coef-row" : "coef-row coef-y";
      const cells = [axis === "x" ? String(segment) : "", axis, ...c.map(formatCoefficient)];
      for (const text of cells) {
        const cell = document.createElement("span");
        cell.textContent = text;
        row.append(cell);
      }
      fragment.append(row);
    }
    this.rows.style.transform = `translateY(${first * ROW_HEIGHT}px)`;
    this.rows.replaceChildren(fragment);
  }
}
