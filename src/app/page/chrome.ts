// The page around the stage: the help overlay and its button, the "unshifted" check box, files
// dropped on the page, and the window's size. Each binding is undone by the function returned.

import { buildHelp } from "./help.ts";
import { deviceWords } from "./device.ts";
import { bindDrop } from "../files/openFile.ts";

export interface ChromeElements {
  help: HTMLElement;
  helpButton: HTMLElement;
  unshifted: HTMLInputElement;
}

export interface ChromeActions {
  toggleHelp(show?: boolean): void;
  /** The help's button: the legend of the marks back on screen. */
  showLegend(): void;
  unshifted(checked: boolean): void;
  openFile(file: File): void;
  resize(): void;
}

export function bindChrome(el: ChromeElements, actions: ChromeActions): () => void {
  buildHelp(el.help, { close: () => actions.toggleHelp(false), showLegend: () => actions.showLegend() });
  // The line that says what the app is ends with the device's way to the help.
  const pointer = document.getElementById("about-pointer");
  if (pointer) pointer.textContent = deviceWords().helpPointer;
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
