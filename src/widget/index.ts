// The widget module (dist/widget/quintic-loop.js): importing it defines <quintic-loop>. Guarded,
// so that two copies on one page (the module and embed.html's bundle, or a second script tag)
// do not throw "already defined".

import { QuinticLoopElement, TAG } from "./quinticLoop.ts";

export { QuinticLoopElement, TAG, type ContourChangeDetail } from "./quinticLoop.ts";

declare global {
  interface HTMLElementTagNameMap {
    "quintic-loop": QuinticLoopElement;
  }
}

if (typeof customElements !== "undefined" && customElements.get(TAG) === undefined) {
  customElements.define(TAG, QuinticLoopElement);
}
