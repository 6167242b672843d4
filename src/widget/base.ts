// What the element stands on: its tag, and HTMLElement, or a stand-in where there is no DOM, so
// that importing the widget in Node (server-side rendering, a DOM-less test runner) never throws;
// and its console messages, each said once: a page that keeps setting the same bad value, or a
// frame that keeps failing, must not flood the console.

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

// A host that keeps setting new bad values must not grow the set of messages said forever.
const MAX_REMEMBERED = 100;

export class ConsoleOnce {
  private readonly said = new Set<string>();

  constructor(private readonly prefix: string) {}

  warn(message: string): void {
    if (this.firstTime(message)) console.warn(`${this.prefix} ${message}`);
  }

  error(message: string): void {
    const text = `${this.prefix} ${message}`;
    if (this.firstTime(text)) console.error(text);
  }

  /** True the first time `text` is seen (within the last MAX_REMEMBERED distinct ones). */
  private firstTime(text: string): boolean {
    if (this.said.has(text)) return false;
    if (this.said.size >= MAX_REMEMBERED) this.said.clear();
    this.said.add(text);
    return true;
  }
}
