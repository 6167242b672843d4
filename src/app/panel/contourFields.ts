// The panel's Contour folder: the nine parameters, each a number field under the one rule
// (page/numberField.ts) and applied as it is typed, so the loop follows the digits. On a loop
// with hand-set via points two things differ, and the folder says so before anything happens:
// a new VIA_POINT_COUNT draws the seed's points afresh (the edits go; Undo brings them back), so
// it is applied only when the typing ends; and the ranges (bounds, VEL_THRESH, ACC_THRESH) only
// shape via points drawn from then on, so those fields carry a "new" mark.

import type GUI from "lil-gui";
import type { Controller, NumberController } from "lil-gui";
import { PARAM_SPECS, type ParamName } from "../../core/index.ts";
import { bindNumberField } from "../page/numberField.ts";
import type { DocumentStore } from "../store/index.ts";

export interface ContourFieldsHost {
  readonly store: DocumentStore;
  message(text: string): void;
}

/** The parameters that only say how fresh via points are drawn (docs/format.md: the `via` key keeps them). */
const FRESH_ONLY: ReadonlySet<ParamName> = new Set(["minX", "maxX", "minY", "maxY", "velThresh", "accThresh"]);

const FRESH_ONLY_TITLE =
  "On this edited loop it applies only to via points drawn from now on: inserted, re-randomised (R), or all of them after Reset to seed";

export class ContourFields {
  readonly controllers: Controller[] = [];
  private readonly marks: HTMLElement[] = [];
  private readonly hint: HTMLParagraphElement;
  /** Each field's value when it was last focused: typing applies as it goes, so "changed" is from there. */
  private readonly atFocus = new Map<ParamName, number>();

  constructor(
    folder: GUI,
    values: Record<ParamName, number>,
    private readonly host: ContourFieldsHost,
  ) {
    const { store } = host;
    const edited = () => store.document.viaPoints !== null;
    for (const spec of PARAM_SPECS) {
      const c = folder.add(values, spec.name).name(spec.seedName);
      // Arrow keys and drags move whole numbers; "false": do not snap typed values silently.
      if (spec.integer) (c as NumberController).step(1, false);
      c.onChange((value: number) => {
        // Over hand edits a count is applied when the typing ends: "12" passes through "1".
        if (spec.name === "viaPointCount" && edited()) return;
        store.dispatch({ type: "setParam", name: spec.name, value }, false);
      });
      bindNumberField(c, {
        rule: () => ({ label: spec.seedName, min: spec.min, max: spec.max, integer: spec.integer }),
        current: () => store.document.params[spec.name],
        apply: (value) => this.apply(spec.name, value),
        message: (text) => host.message(text),
      });
      const input = (c as unknown as { $input?: HTMLInputElement }).$input;
      input?.addEventListener("focus", () => this.atFocus.set(spec.name, store.document.params[spec.name]));
      if (spec.name === "viaPointCount") input?.addEventListener("focus", () => this.warnCount());
      if (FRESH_ONLY.has(spec.name)) this.marks.push(freshMark(c));
      this.controllers.push(c);
    }
    this.hint = document.createElement("p");
    this.hint.className = "gui-hint";
    this.hint.textContent =
      "This loop has hand-set via points. A new VIA_POINT_COUNT draws the seed's points afresh and drops the edits (Undo brings them back). Fields marked “new” apply only to via points drawn from now on.";
    folder.$children.append(this.hint);
    this.refresh();
  }

  /** The marks and the hint follow whether the loop is edited. */
  refresh(): void {
    const edited = this.host.store.document.viaPoints !== null;
    this.hint.hidden = !edited;
    for (const mark of this.marks) mark.hidden = !edited;
  }

  private apply(name: ParamName, value: number): void {
    const { store } = this.host;
    const edited = store.document.viaPoints !== null;
    const changes = (this.atFocus.get(name) ?? store.document.params[name]) !== value;
    const notes = store.dispatch({ type: "setParam", name, value });
    for (const note of notes) this.host.message(note);
    if (edited && changes && FRESH_ONLY.has(name) && store.document.viaPoints !== null) {
      const spec = PARAM_SPECS.find((s) => s.name === name)!;
      this.host.message(
        `${spec.seedName} applies to via points drawn from now on (inserted, re-randomised, or after Reset to seed); the hand-set ones keep their values`,
      );
    }
  }

  private warnCount(): void {
    const doc = this.host.store.document;
    if (doc.viaPoints === null) return;
    this.host.message(
      `This loop has ${doc.viaPoints.length} hand-set via points: a new VIA_POINT_COUNT draws that many from the seed instead and drops the edits (Undo brings them back)`,
    );
  }
}

/** A "new" mark beside a field's name, shown while the loop is edited. */
function freshMark(c: Controller): HTMLElement {
  const mark = document.createElement("span");
  mark.className = "fresh-only";
  mark.textContent = "new";
  mark.title = FRESH_ONLY_TITLE;
  c.$name.append(" ", mark);
  return mark;
}
