// What the element stands on: its tag, and HTMLElement, or a stand-in where there is no DOM, so
// that importing the widget in Node (server-side rendering, a DOM-less test runner) never throws.

/** The element's tag name, "quintic-loop". */
export const TAG = "quintic-loop";

/**
 * HTMLElement where there is a DOM; elsewhere a stand-in that the class can extend. There the
 * element is not defined (index.ts defines it only where customElements exists), and
 * constructing one says why it cannot be.
 */
export const ElementBase: typeof HTMLElement =
  typeof HTMLElement === "undefined"
    ? (class {
        constructor() {
          throw new TypeError(`<${TAG}> needs a DOM (HTMLElement and customElements); there is none here`);
        }
      } as unknown as typeof HTMLElement)
    : HTMLElement;
