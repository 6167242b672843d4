// The panel's morph controls: the button and the morph time, a number field under the panel's
// one rule (page/numberField.ts): out of range, the nearest allowed time with a sentence naming
// the range; text that is no number changes nothing, said too.

import type GUI from "lil-gui";
import { bindNumberField } from "../page/numberField.ts";
import { MORPH_TIME, type MorphController } from "./morph.ts";

export interface MorphFieldsHost {
  readonly morphs: MorphController;
  morph(): void;
  message(text: string): void;
}

export function addMorphFields(folder: GUI, host: MorphFieldsHost): void {
  folder.add({ morph: () => host.morph() }, "morph").name("Morph to next seed");
  const fields = { seconds: host.morphs.seconds };
  const c = folder.add(fields, "seconds").name(MORPH_TIME.label);
  bindNumberField(c, {
    rule: () => MORPH_TIME,
    current: () => host.morphs.seconds,
    apply: (seconds) => void host.morphs.setSeconds(seconds), // allowed by the rule: never refused
    message: (text) => host.message(text),
  });
}
