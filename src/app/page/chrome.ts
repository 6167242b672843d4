// The page around the stage: the help overlay and its button, the "unshifted" check box, files
// dropped on the page, and the window's size. Each binding is undone by the function returned.

import { buildHelp } from "./help.ts";
import { bindDrop } from "../files/openFile.ts";

export interface ChromeElements {
  help: HTMLElement;
  helpButton: HTMLElement;
  unshifted: HTMLInputElement;
}

export interface ChromeActions {
  toggleHelp(show?: boolean): void;
  unshifted(checked: boolean): void;
  openFile(file: File): void;
  resize(): void;
}

export function bindChrome(el: ChromeElements, actions: ChromeActions): () => void {
  buildHelp(el.help, () => actions.toggleHelp(false));
  const onHelp = () => actions.toggleHelp();
  const onUnshifted = () => actions.unshifted(el.unshifted.checked);
  const onResize = () => actions.resize();
  el.helpButton.addEventListener("click", onHelp);
  el.unshifted.addEventListener("change", onUnshifted);
  window.addEventListener("resize", onResize);
  const undrop = bindDrop(document.body, (file) => actions.openFile(file));
  return () => {
    el.helpButton.removeEventListener("click", onHelp);
    el.unshifted.removeEventListener("change", onUnshifted);
    window.removeEventListener("resize", onResize);
    undrop();
  };
}
