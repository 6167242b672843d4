// The keyboard help overlay, built once from the shortcut table.

import { POINTER_HELP, SHORTCUTS } from "./keyboard.ts";

export function buildHelp(root: HTMLElement, onClose: () => void): void {
  const title = document.createElement("h2");
  title.textContent = "Keyboard, mouse and touch";
  const list = document.createElement("dl");
  const rows: (readonly [string, string])[] = [
    ...SHORTCUTS.map((s) => [s.label, s.description] as const),
    ...POINTER_HELP,
  ];
  for (const [key, what] of rows) {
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
