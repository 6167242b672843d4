// The keyboard help overlay, built once from the shortcut table.

import { SHORTCUTS } from "./keyboard.ts";

export function buildHelp(root: HTMLElement, onClose: () => void): void {
  const title = document.createElement("h2");
  title.textContent = "Keyboard and mouse";
  const list = document.createElement("dl");
  for (const [key, what] of SHORTCUTS) {
    const dt = document.createElement("dt");
    dt.textContent = key;
    const dd = document.createElement("dd");
    dd.textContent = what;
    list.append(dt, dd);
  }
  const close = document.createElement("button");
  close.type = "button";
  close.textContent = "Close";
  close.addEventListener("click", onClose);
  root.append(title, list, close);
}
