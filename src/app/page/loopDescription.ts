// The canvas's text alternative: what a screen reader user is told about the loop on screen (a
// visually hidden description the canvas points at), and a polite announcement when the loop
// becomes another one. Both follow the loop once a change settles, never per frame or per
// pointer move of a drag.

import type { Generated } from "../../core/index.ts";
import { describeLoop } from "../../render/index.ts";

const SETTLE_MS = 300;

export class LoopDescription {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private announced: string | null = null;

  constructor(
    private readonly description: HTMLElement,
    private readonly live: HTMLElement,
  ) {}

  /** The loop shown now; the first call describes it without announcing it. */
  update(generated: Generated): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      const text = describeLoop(generated);
      if (text === this.description.textContent) return;
      this.description.textContent = text;
      const key = `${generated.seed}\u0000${generated.contour.viaPointCount}`;
      if (this.announced !== null && key !== this.announced) this.live.textContent = `New loop. ${text}`;
      this.announced = key;
    }, SETTLE_MS);
  }

  dispose(): void {
    if (this.timer !== null) clearTimeout(this.timer);
  }
}
