// The widget module (`quintic-loops/widget`, and dist/widget/quintic-loop.js): importing it
// defines <quintic-loop> where there is a DOM. Guarded, so that two copies on one page (the
// module and embed.html's bundle, or a second script tag) do not throw "already defined", and
// so that importing it where there is no customElements (Node, server-side rendering) is safe.

import { TAG } from "./base.ts";
import type { ContourChangeDetail } from "./contourChange.ts";
import { QuinticLoopElement } from "./quinticLoop.ts";

export { TAG } from "./base.ts";
export { QuinticLoopElement } from "./quinticLoop.ts";
export type { ContourChangeDetail } from "./contourChange.ts";
export type { ReflectedProperties } from "./properties.ts";
export type { ThemeChoice } from "./attributes.ts";
export type { ColourBy, DrawMode, Pacing } from "../render/index.ts";

declare global {
  interface HTMLElementTagNameMap {
    "quintic-loop": QuinticLoopElement;
  }
  interface HTMLElementEventMap {
    /** A <quintic-loop> shows a new loop (bubbles, composed): its share query and JSON. */
    "contour-change": CustomEvent<ContourChangeDetail>;
  }
}

if (typeof customElements !== "undefined" && customElements.get(TAG) === undefined) {
  customElements.define(TAG, QuinticLoopElement);
}
