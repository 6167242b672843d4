// The widget's text alternative, inside its shadow root: the canvas is an image whose accessible
// name names the seed, described by a visually hidden paragraph (seed, n, L, the bounding box, the
// random points), and a polite live region announces regenerations and corrected attributes.
// Everything follows a change once it settles, never per frame. The paragraph is render's
// describeLoop, the app's too. (In the first file, not a lazy chunk: a copy loaded from a blob:
// URL cannot load chunks, and the text alternative must never depend on them.)

import type { Generated } from "../core/index.ts";
import { describeLoop } from "../render/scene/describeLoop.ts";

/** How long a change must rest before it is described and announced (a slider drags through many). */
export const SETTLE_MS = 250;

let ids = 0;

/** The image's accessible name. */
export function loopName(seed: string): string {
  return `Quintic loop from seed “${seed}”`;
}

function hidden(tag: "p" | "div"): HTMLElement {
  const el = document.createElement(tag);
  el.className = "visually-hidden";
  return el;
}

export class WidgetDescription {
  /** The visually hidden paragraph the image points at. */
  readonly description = hidden("p");
  /** The polite live region (role status). */
  readonly live = hidden("div");
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: { generated: Generated | null; problems: string[] } = { generated: null, problems: [] };
  /** What the last description was of (null: nothing described yet, so nothing to announce). */
  private describedKey: string | null = null;
  /** Corrections said once: an attribute left wrong is not announced again at every change. */
  private readonly announced = new Set<string>();

  /**
   * @param image the element with role="img" (named and described here)
   * @param guard runs the settled update so that nothing throws into the host page
   */
  constructor(
    private readonly image: HTMLElement,
    private readonly guard: (run: () => void) => void,
  ) {
    this.description.id = `quintic-loop-description-${++ids}`;
    this.image.setAttribute("role", "img");
    this.image.setAttribute("aria-label", "Quintic loop");
    this.image.setAttribute("aria-describedby", this.description.id);
    this.live.setAttribute("role", "status");
    this.live.setAttribute("aria-live", "polite");
  }

  /** The element's state after an update: the loop drawn (when it changed) and the attributes corrected. */
  changed(generated: Generated | null, problems: readonly string[]): void {
    if (generated !== null) {
      this.pending.generated = generated;
      // The name is cheap and says which loop this is at once; the rest waits for the change to settle.
      this.image.setAttribute("aria-label", loopName(generated.seed));
    }
    for (const problem of problems) {
      if (this.announced.has(problem)) continue;
      this.announced.add(problem);
      this.pending.problems.push(problem);
    }
    if (this.pending.generated === null && this.pending.problems.length === 0) return;
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      this.guard(() => this.settle());
    }, SETTLE_MS);
  }

  /** Stops the pending timer (the element left the page); what was pending is said after the next change. */
  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  private settle(): void {
    const { generated, problems } = this.pending;
    this.pending = { generated: null, problems: [] };
    const parts: string[] = [];
    if (problems.length > 0) parts.push(`Corrected: ${problems.join("; ")}.`);
    if (generated !== null) {
      const text = describeLoop(generated);
      const first = this.describedKey === null;
      if (text !== this.description.textContent) {
        this.description.textContent = text;
        // The first loop is described, not announced: it is what the page opened with.
        if (!first) parts.push(`New loop. ${text}`);
      }
      this.describedKey = text;
    }
    if (parts.length > 0) this.live.textContent = parts.join(" ");
  }
}
