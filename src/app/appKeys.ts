// The app's keys: each key of page/keyboard.ts bound to what the actions, edit mode and the stage
// do, apart from the composition root so that app.ts stays the wiring and nothing else.

import { hideNotice } from "../ui/notice.ts";
import type { AppActions } from "./actions.ts";
import type { EditMode } from "./edit/editMode.ts";
import { bindKeys } from "./page/keyboard.ts";
import type { Stage } from "./stage/stage.ts";

/** Binds the keys; returns the function that unbinds them. */
export function bindAppKeys(a: AppActions, edit: EditMode, stage: Stage, notice: HTMLElement): () => void {
  return bindKeys({
    togglePlay: () => a.togglePlay(),
    newSeed: () => a.newSeed(),
    morph: () => a.morph(),
    step: (direction, big) => a.step(direction, big),
    fit: () => a.fit(),
    zoom: (factor) => stage.zoomBy(factor),
    pan: (dx, dy) => stage.panByFraction(dx, dy),
    toggleHelp: () => a.toggleHelp(),
    undo: () => a.undo(),
    redo: () => a.redo(),
    toggleEdit: () => edit.toggle(),
    deletePoint: () => edit.deleteSelected(),
    rerandomisePoint: () => edit.rerandomiseSelected(),
    escape: () => {
      a.toggleHelp(false);
      hideNotice(notice);
      if (edit.active) edit.select(null);
    },
  });
}
