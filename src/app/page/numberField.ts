// Every number field of the panel under one rule (core's readNumberField): typed text that is a
// number out of range becomes the nearest allowed value, text that is no number changes nothing,
// and either way a sentence names the field, the value used or kept and the range. lil-gui
// parses as it types (parseFloat: "12abc" is 12, "1e9" a slider's max) and may apply that live;
// the typed text is judged once, when it is committed (Enter or leaving the field), and what it
// applied live is replaced by the rule's value or by the value from before the typing.

import type { Controller } from "lil-gui";
import { describeNumberRule, nearestInRule, readNumberField, type NumberRule } from "../../core/internal.ts";

export interface NumberFieldHost {
  /** The field's rule now (a range may follow the loop: t, the lap duration). */
  rule(): NumberRule;
  /** The value in use. */
  current(): number;
  /** Uses `value`, allowed by the rule: the change is finished. */
  apply(value: number): void;
  message(text: string): void;
}

/** lil-gui's own parts of a number controller that the rule needs. */
interface NumberParts {
  readonly $input?: HTMLInputElement;
  readonly object: Record<string, unknown>;
  readonly property: string;
}

/**
 * Binds `controller` (a lil-gui number field, slider or not) to the rule: its finished changes
 * go to host.apply, typed ones through readNumberField with the sentence. Live changes while
 * typing or dragging stay the controller's own onChange. The title names the range.
 */
export function bindNumberField(controller: Controller, host: NumberFieldHost): void {
  const parts = controller as unknown as NumberParts;
  const input = parts.$input;
  const show = (value: number) => {
    parts.object[parts.property] = value;
    controller.updateDisplay();
  };
  controller.domElement.title = `${host.rule().label}: ${describeNumberRule(host.rule())}`;
  let before = host.current();
  /** The commit was judged here: lil-gui's finish callback right after it is the same commit. */
  let judged = false;
  input?.addEventListener("focus", () => {
    before = host.current();
    controller.domElement.title = `${host.rule().label}: ${describeNumberRule(host.rule())}`;
  });
  input?.addEventListener("change", () => {
    judged = true;
    setTimeout(() => (judged = false), 0); // lil-gui's finish, if it comes, is in this same task
    const { value, note } = readNumberField(host.rule(), input.value, before);
    if (note !== null) host.message(note);
    const used = value ?? before;
    host.apply(used);
    show(host.current());
    before = host.current();
  });
  // A drag on the slider or the field, or the arrow keys: always a number, kept in range here too.
  controller.onFinishChange((value: number) => {
    if (judged) return;
    if (typeof value === "number" && Number.isFinite(value)) host.apply(nearestInRule(host.rule(), value));
    show(host.current());
    before = host.current();
  });
}
