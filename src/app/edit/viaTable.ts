// x, y, vx, vy, ax, ay of every via point, editable by typing. Rows exist only where the scroll
// box shows them (10^4 via points would be 6·10^4 inputs), and are reused as it scrolls or the
// loop changes, so a field being typed in keeps its focus and its text. A typed value goes to
// the store like any edit: the same checks, the same sentences, one undo step; the field then
// shows the value in use at once (the document's: the loop on screen follows a frame later).
// A row selects its via point when it is worked on (typed in, or pressed with a pointer), not
// when Tab passes through it: Delete must not land on a row that was only passed.

import { LIMITS, type ViaPoint } from "../../core/index.ts";
import { scrollTable } from "../page/scrollTable.ts";
import { isDecimalNumber, VIA_FIELDS, type ViaField } from "../../core/internal.ts";

const ROW_HEIGHT = 22;
const OVERSCAN = 6;

export interface ViaTableHost {
  viaPoints(): readonly Readonly<ViaPoint>[];
  selected(): number | null;
  select(index: number): void;
  /** Sets via point `index`; returns the point now in use (clamped, perhaps), or null. */
  setPoint(index: number, point: ViaPoint): Readonly<ViaPoint> | null;
  message(text: string): void;
}

interface Row {
  readonly element: HTMLDivElement;
  readonly label: HTMLSpanElement;
  readonly inputs: Record<ViaField, HTMLInputElement>;
  index: number;
}

export class ViaTable {
  private readonly scroller: HTMLDivElement;
  private readonly spacer: HTMLDivElement;
  private readonly rowBox: HTMLDivElement;
  private readonly summary: HTMLParagraphElement;
  private readonly rows: Row[] = [];

  constructor(
    root: HTMLElement,
    private readonly host: ViaTableHost,
  ) {
    ({
      summary: this.summary,
      scroller: this.scroller,
      spacer: this.spacer,
      rows: this.rowBox,
    } = scrollTable(root, "via-row", ["#", ...VIA_FIELDS]));
    this.scroller.addEventListener("scroll", () => this.render());
  }

  private isOpen(): boolean {
    const details = this.scroller.closest("details");
    return details === null || details.open;
  }

  /** The loop or the selection changed: show it (when the box is open). */
  update(edited: boolean): void {
    const count = this.host.viaPoints().length;
    this.summary.textContent = `${count} via points${edited ? ", edited by hand" : ", as the seed draws them"}. Type a value and press Enter.`;
    this.spacer.style.height = `${count * ROW_HEIGHT}px`;
    if (this.isOpen()) this.render();
  }

  /** Scrolls the selected row into view. */
  reveal(): void {
    const i = this.host.selected();
    if (i === null || !this.isOpen()) return;
    const top = i * ROW_HEIGHT,
      height = this.scroller.clientHeight;
    if (top < this.scroller.scrollTop || top + ROW_HEIGHT > this.scroller.scrollTop + height) {
      this.scroller.scrollTop = Math.max(0, top - height / 2);
    }
    this.render();
  }

  render(): void {
    const via = this.host.viaPoints();
    const height = this.scroller.clientHeight || 160;
    const first = Math.max(0, Math.floor(this.scroller.scrollTop / ROW_HEIGHT) - OVERSCAN);
    const last = Math.min(via.length, Math.ceil((this.scroller.scrollTop + height) / ROW_HEIGHT) + OVERSCAN);
    while (this.rows.length < last - first) this.rows.push(this.makeRow());
    const focused = document.activeElement;
    const selected = this.host.selected();
    for (let k = 0; k < this.rows.length; k++) {
      const row = this.rows[k];
      const index = first + k;
      row.element.hidden = index >= last;
      if (index >= last) continue;
      const moved = row.index !== index;
      row.index = index;
      row.label.textContent = String(index);
      row.element.classList.toggle("selected", index === selected);
      for (const field of VIA_FIELDS) {
        const input = row.inputs[field];
        // A field being typed in keeps its text, unless its row now shows another point.
        if (input === focused && !moved) continue;
        input.value = String(via[index][field]);
        input.setAttribute("aria-label", `via point ${index} ${field}`);
      }
    }
    this.rowBox.style.transform = `translateY(${first * ROW_HEIGHT}px)`;
  }

  private makeRow(): Row {
    const element = document.createElement("div");
    element.className = "via-row";
    const label = document.createElement("span");
    element.append(label);
    const inputs = {} as Record<ViaField, HTMLInputElement>;
    const row: Row = { element, label, inputs, index: -1 };
    for (const field of VIA_FIELDS) {
      const input = document.createElement("input");
      input.type = "text";
      input.inputMode = "decimal";
      input.spellcheck = false;
      input.addEventListener("pointerdown", () => this.host.select(row.index));
      input.addEventListener("input", () => this.host.select(row.index));
      input.addEventListener("change", () => this.commit(row.index, field, input));
      inputs[field] = input;
      element.append(input);
    }
    this.rowBox.append(element);
    return row;
  }

  private commit(index: number, field: ViaField, input: HTMLInputElement): void {
    const point = this.host.viaPoints()[index];
    if (point === undefined) return;
    const text = input.value.trim();
    if (!isDecimalNumber(text)) {
      this.host.message(
        `via point ${index} ${field}: ${JSON.stringify(text.slice(0, 20))} is not a number; keeping ${point[field]} (allowed: a number from ${-LIMITS.maxViaValue} to ${LIMITS.maxViaValue})`,
      );
      input.value = String(point[field]);
      return;
    }
    this.host.select(index);
    const used = this.host.setPoint(index, { ...point, [field]: Number(text) });
    // The value in use (it may have been clamped, and then a sentence said so).
    const value = used?.[field] ?? point[field];
    input.value = String(value);
    if (used !== null && value === Number(text)) this.host.message(`via point ${index} ${field} = ${value}`);
  }
}
