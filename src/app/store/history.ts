// A bounded undo history of snapshots. Pure bookkeeping: it neither knows what a snapshot is
// nor when one is finished; the store decides that.

export class History<T> {
  private readonly past: T[] = [];
  private readonly future: T[] = [];

  constructor(private readonly limit = 500) {}

  /** `before` is what undo goes back to; a new change forgets what redo could bring back. */
  record(before: T): void {
    this.past.push(before);
    if (this.past.length > this.limit) this.past.shift();
    this.future.length = 0;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** The snapshot to show instead of `current`, or null when there is nothing to undo. */
  undo(current: T): T | null {
    const before = this.past.pop();
    if (before === undefined) return null;
    this.future.push(current);
    return before;
  }

  redo(current: T): T | null {
    const after = this.future.pop();
    if (after === undefined) return null;
    this.past.push(current);
    return after;
  }
}
