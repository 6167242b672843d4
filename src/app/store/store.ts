// The one change path for the shared document. Everything that changes it (panel, keys, links,
// files, later the edit mode) dispatches a command; everything that shows it (the picture, the
// panel's fields, the URL) subscribes. A change that is still under way (typing, dragging) is
// dispatched with `finished: false`: subscribers see it live, the history does not, and the
// finished change becomes one history entry however many steps it took.

import type { ParamName } from "../../core/index.ts";
import { History } from "./history.ts";
import { applyCommand, type Command } from "./commands.ts";
import { sameDocument, type LoopDocument } from "./document.ts";

/** Why the document changed: an edit, or a step through the history. */
export type ChangeCause = "edit" | "undo" | "redo";

export interface Change {
  readonly document: LoopDocument;
  readonly previous: LoopDocument;
  readonly cause: ChangeCause;
  /** False while the change is under way (mid-typing, mid-drag). */
  readonly finished: boolean;
}

export type Listener = (change: Change) => void;

export class DocumentStore {
  private current: LoopDocument;
  /** The last finished state: what undo returns to, and what an unfinished change started from. */
  private settled: LoopDocument;
  private readonly history: History<LoopDocument>;
  private readonly listeners = new Set<Listener>();

  constructor(initial: LoopDocument, historyLimit = 500) {
    this.current = this.settled = initial;
    this.history = new History(historyLimit);
  }

  get document(): LoopDocument {
    return this.current;
  }

  get canUndo(): boolean {
    return this.current !== this.settled || this.history.canUndo;
  }

  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Subscribes; returns the unsubscriber. */
  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /**
   * Applies `command`; returns the sentences the user should read (corrections, refusals).
   * `finished` false: a step of a change under way, kept out of the history until it ends.
   */
  dispatch(command: Command, finished = true): readonly string[] {
    const previous = this.current;
    const { document, notes } = applyCommand(previous, command, finished);
    if (!sameDocument(document, previous)) this.current = document;
    if (finished) {
      if (sameDocument(this.current, this.settled)) {
        // Typed back to where it started: nothing to remember, nothing left under way.
        this.current = this.settled;
      } else {
        this.history.record(this.settled);
        this.settled = this.current;
      }
    }
    // A finished change is announced even when this last step changed nothing (its earlier
    // steps did), so that the panel can show the value in use.
    if (this.current !== previous || finished) this.emit({ document: this.current, previous, cause: "edit", finished });
    return notes;
  }

  undo(): boolean {
    // A change under way is dropped first: undo means "back to before what I was doing".
    const target = this.current !== this.settled ? this.settled : this.history.undo(this.settled);
    if (target === null) return false;
    this.move(target, "undo");
    return true;
  }

  redo(): boolean {
    if (this.current !== this.settled) return false;
    const target = this.history.redo(this.settled);
    if (target === null) return false;
    this.move(target, "redo");
    return true;
  }

  private move(target: LoopDocument, cause: ChangeCause): void {
    const previous = this.current;
    this.current = this.settled = target;
    this.emit({ document: target, previous, cause, finished: true });
  }

  private emit(change: Change): void {
    for (const listener of [...this.listeners]) listener(change);
  }
}

/**
 * Whether an automatic view should refit: a new seed or parameter gives another loop; r only
 * adds points, and a hand edit is made in the view the user is looking at.
 */
export function movesTheLoop(change: Change): boolean {
  const { document: next, previous } = change;
  if (next.seed !== previous.seed) return true;
  const edit = next.viaPoints !== null && next.viaPoints !== previous.viaPoints;
  return (
    (Object.keys(next.params) as ParamName[]).some(
      (name) =>
        name !== "randPointCount" && !(edit && name === "viaPointCount") && next.params[name] !== previous.params[name],
    ) ||
    (next.viaPoints === null && previous.viaPoints !== null)
  );
}
