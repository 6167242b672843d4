// The help overlay, built once from the shortcut table and the gestures: on a touch screen the
// gestures come first and the keys last (a phone rarely has keys), and Close sits at the top,
// in view on a small screen however long the list.

import { MOUSE_HELP, SHORTCUTS, TOUCH_HELP } from "./keyboard.ts";
import { touchFirst } from "./device.ts";

export interface HelpActions {
  close(): void;
  /** Brings the legend of the marks back (it can be put away). */
  showLegend(): void;
}

type Rows = readonly (readonly [string, string])[];

function section(title: string, rows: Rows): HTMLElement[] {
  const heading = document.createElement("h3");
  heading.className = "help-section";
  heading.textContent = title;
  const list = document.createElement("dl");
  for (const [key, what] of rows) {
    const dt = document.createElement("dt");
    dt.textContent = key;
    const dd = document.createElement("dd");
    dd.textContent = what;
    list.append(dt, dd);
  }
  return [heading, list];
}

function button(text: string, className: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement("button");
  b.type = "button";
  b.className = className;
  b.textContent = text;
  b.addEventListener("click", onClick);
  return b;
}

export function buildHelp(root: HTMLElement, actions: HelpActions): void {
  const touch = touchFirst();
  const head = document.createElement("div");
  head.className = "help-head";
  const title = document.createElement("h2");
  title.textContent = touch ? "Touch, keyboard and mouse" : "Keyboard, mouse and touch";
  head.append(title, button("Close", "help-close", actions.close));
  const keys: Rows = SHORTCUTS.map((s) => [s.label, s.description] as const);
  const parts = touch
    ? [...section("Touch", TOUCH_HELP), ...section("Keys", keys), ...section("Mouse", MOUSE_HELP)]
    : [...section("Keys", keys), ...section("Mouse", MOUSE_HELP), ...section("Touch", TOUCH_HELP)];
  const legend = button("Show the legend of the marks", "help-legend", () => {
    actions.showLegend();
    actions.close();
  });
  root.append(head, ...parts, legend);
}
