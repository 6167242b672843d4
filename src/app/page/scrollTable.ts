// The frame of a virtualised table (the coefficients, the via points): a summary line, a header
// row, and a scroll box whose spacer is as tall as every row while only the visible rows exist.

export interface ScrollTable {
  readonly summary: HTMLParagraphElement;
  readonly scroller: HTMLDivElement;
  readonly spacer: HTMLDivElement;
  /** Where the visible rows go, moved down the spacer as it scrolls. */
  readonly rows: HTMLDivElement;
}

/** Builds the frame into `root`, the header's cells `columns` in a row of class `rowClass`. */
export function scrollTable(root: HTMLElement, rowClass: string, columns: readonly string[]): ScrollTable {
  const element = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string) => {
    const made = document.createElement(tag);
    made.className = className;
    return made;
  };
  const summary = element("p", "coef-summary");
  const header = element("div", `${rowClass} coef-head`);
  for (const name of columns) {
    const cell = document.createElement("span");
    cell.textContent = name;
    header.append(cell);
  }
  const scroller = element("div", "coef-scroll");
  const spacer = element("div", "coef-spacer");
  const rows = element("div", "coef-rows");
  spacer.append(rows);
  scroller.append(spacer);
  root.append(summary, header, scroller);
  return { summary, scroller, spacer, rows };
}
