// Issue 24, item 5: importing the widget where there is no DOM (Node, server-side rendering, a
// DOM-less test runner) must not throw; it threw "HTMLElement is not defined". The element is
// defined only where customElements exists, and constructing one there says why it cannot be.

import { describe, expect, it } from "vitest";

describe("the widget module without a DOM", () => {
  it("imports in Node and defines nothing", async () => {
    expect(typeof globalThis.HTMLElement).toBe("undefined");
    expect(typeof globalThis.customElements).toBe("undefined");
    const widget = await import("../../src/widget/index.ts");
    expect(widget.TAG).toBe("quintic-loop");
    expect(typeof widget.QuinticLoopElement).toBe("function");
    expect(Object.keys(widget).sort()).toEqual(["QuinticLoopElement", "TAG"]);
  });

  it("keeps its properties on the class, and refuses to construct one with a reason", async () => {
    const { QuinticLoopElement } = await import("../../src/widget/index.ts");
    const names = Object.getOwnPropertyNames(QuinticLoopElement.prototype);
    for (const name of ["seed", "n", "T", "via", "morph", "colourBy", "playing", "appUrl", "query"]) {
      expect(names).toContain(name);
    }
    expect(() => new QuinticLoopElement()).toThrow("<quintic-loop> needs a DOM (HTMLElement and customElements)");
  });
});
