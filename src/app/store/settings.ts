// View preferences (what to draw, how to frame it, export choices): like the document, frozen
// snapshots behind one update path with subscribers, but with no history: undo is for the loop,
// not for which checkboxes are ticked.

export type SettingsListener<T> = (next: Readonly<T>, previous: Readonly<T>) => void;

export class Settings<T extends object> {
  private value: Readonly<T>;
  private readonly listeners = new Set<SettingsListener<T>>();

  constructor(initial: T) {
    this.value = Object.freeze({ ...initial });
  }

  get current(): Readonly<T> {
    return this.value;
  }

  /** Replaces the fields in `patch`; subscribers hear of it only when one of them changed. */
  update(patch: Partial<T>): void {
    const previous = this.value;
    const keys = Object.keys(patch) as (keyof T)[];
    if (keys.every((key) => Object.is(previous[key], patch[key]))) return;
    this.value = Object.freeze({ ...previous, ...patch });
    for (const listener of [...this.listeners]) listener(this.value, previous);
  }

  subscribe(listener: SettingsListener<T>): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
