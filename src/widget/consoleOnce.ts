// The widget's console messages, each said once: a page that keeps setting the same bad value,
// or a frame that keeps failing, must not flood the console.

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
