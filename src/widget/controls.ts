// The bottom dock: the optional control bar (its buttons load with the first `controls`:
// controlBar.ts, through lazy.ts) and the "Open in app" link. Plain DOM in the shadow root.

import type { ControlBar, ControlsHost } from "./features/controlBar.ts";
import { CONTROL_BAR, type Loader } from "./lazy.ts";
import type { WidgetLap } from "./features/recordLap.ts";

export type { ControlsHost } from "./features/controlBar.ts";

export class Controls {
  /** The bottom strip holding both: the link wraps above the bar when a narrow frame has no room. */
  readonly dock = document.createElement("div");
  readonly bar = document.createElement("div");
  readonly link = document.createElement("a");
  #buttons: ControlBar | null = null;
  #shown: [controls: boolean, playing: boolean, speed: number] = [false, false, 1];

  /**
   * `lap()`: the loop as shown now, for Record; `load`: the element's loader (lazy.ts).
   */
  constructor(
    private readonly host: ControlsHost,
    private readonly lap: () => WidgetLap | null,
    private readonly load: Loader,
  ) {
    const { bar, link, dock } = this;
    bar.className = "bar";
    bar.setAttribute("part", "controls");
    bar.hidden = true;
    link.className = "app-link";
    link.setAttribute("part", "app-link");
    link.textContent = "Open in app";
    link.target = "_blank";
    link.rel = "noopener";
    dock.className = "dock";
    dock.append(bar, link);
  }

  /** The bar shown or not, and its play button and slider; the first shown loads its buttons. */
  show(controls: boolean, playing: boolean, speed: number): void {
    this.#shown = [controls, playing, speed];
    if (this.#buttons === null && controls) {
      const module = CONTROL_BAR.module;
      if (module === null) {
        // Shown once its buttons are in: an empty bar would be a box with nothing to press.
        this.load(CONTROL_BAR, () => this.show(...this.#shown));
        return;
      }
      this.#buttons = new module.ControlBar(this.host, this.lap, this.bar, this.link, this.dock);
    }
    this.bar.hidden = !controls;
    this.#buttons?.show(controls, playing, speed);
  }

  setLink(href: string | null): void {
    this.link.hidden = href === null;
    if (href === null) this.link.removeAttribute("href");
    else this.link.href = href;
  }
}
