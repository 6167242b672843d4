// The panel's morph controls: the button and the morph time, which (like every number field
// here) has no lil-gui min/max: a value out of range is refused with a sentence naming it and
// the range, and the field shows the time still in use.

import type GUI from "lil-gui";
import { isDecimalNumber } from "../../core/internal.ts";
import { MORPH_TIME, morphTimeProblem, type MorphController } from "./morph.ts";

export interface MorphFieldsHost {
  readonly morphs: MorphController;
  morph(): void;
  message(text: string): void;
}

export function addMorphFields(folder: GUI, host: MorphFieldsHost): void {
  folder.add({ morph: () => host.morph() }, "morph").name("Morph to next seed");
  const fields = { seconds: host.morphs.seconds };
  const c = folder.add(fields, "seconds").name(MORPH_TIME.label);
  c.domElement.title = `a number from ${MORPH_TIME.min} to ${MORPH_TIME.max}`;
  const input = (c as unknown as { $input?: HTMLInputElement }).$input;
  const show = () => {
    fields.seconds = host.morphs.seconds;
    c.updateDisplay();
  };
  const refuse = (problem: string) => {
    host.message(`${problem}; keeping ${host.morphs.seconds}`);
    show();
  };
  // lil-gui leaves text that is no number unreported: the field's own change event sees it.
  input?.addEventListener("change", () => {
    const typed = input.value.trim();
    if (!isDecimalNumber(typed)) refuse(morphTimeProblem(typed, JSON.stringify(typed.slice(0, 20)))!);
  });
  c.onFinishChange((value: number) => {
    if (input !== undefined && !isDecimalNumber(input.value.trim())) return;
    const problem = host.morphs.setSeconds(value);
    if (problem !== null) refuse(problem);
    else show();
  });
}
