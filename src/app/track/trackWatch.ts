// A track's draw while it runs and when it ends badly. The draw (up to 1 000 attempts, seconds at
// n = 100) runs in the generator worker; after a moment the status line says "Drawing a track…"
// with the seconds so far and a Cancel button. Cancel ends the worker (loopSource.abort): the loop
// shown stays, and the document goes back to it (undo of the change that asked for the track). A
// draw with no valid track does the same and shows the format's sentence. Nothing half-applied.

import type { DocumentStore, LoopDocument } from "../store/index.ts";

export interface TrackWatchHost {
  readonly store: DocumentStore;
  /** Whether a track's draw is under way (loopSource.drawingTrack). */
  drawing(): boolean;
  /** The attempt the draw has reached (0 before its worker says). */
  attempt(): number;
  /** Ends the generation under way; whether one was. */
  abort(): boolean;
  /** The document of the loop shown (the last good one). */
  shown(): LoopDocument;
  message(text: string): void;
  /** The status line, where the progress and Cancel go (absent: nowhere). */
  readonly status?: HTMLElement;
  /** Something the readout or the Track folder shows changed. */
  changed(): void;
}

/** Said only after this long, so that a quick draw does not flicker. */
const SHOW_AFTER_MS = 300;
const EVERY_MS = 250;

export class TrackWatch {
  private readonly box: HTMLSpanElement;
  private readonly words: HTMLSpanElement;
  private timer: ReturnType<typeof setInterval> | null = null;
  private since = 0;
  /** The last failure's sentence (or the Cancel), until the next track is drawn. */
  private lastProblem: string | null = null;

  constructor(private readonly host: TrackWatchHost) {
    this.box = document.createElement("span");
    this.box.className = "track-progress";
    this.box.hidden = true;
    this.box.setAttribute("role", "status");
    this.words = document.createElement("span");
    const cancel = document.createElement("button");
    cancel.type = "button";
    cancel.className = "track-cancel";
    cancel.textContent = "Cancel";
    cancel.title = "Stop drawing the track: the loop shown stays";
    cancel.addEventListener("click", () => this.cancel());
    this.box.append(this.words, " ", cancel);
    const readout = host.status?.querySelector("#readout");
    if (readout) readout.after(this.box);
    else host.status?.append(this.box);
  }

  /** The sentence of the last draw that failed or was cancelled, or null. */
  get problem(): string | null {
    return this.lastProblem;
  }

  /** Whether the progress line is showing. */
  get showing(): boolean {
    return !this.box.hidden;
  }

  /** A generation may have started: follow it while it is a track's draw. */
  started(): void {
    if (!this.host.drawing() || this.timer !== null) return;
    this.since = performance.now();
    this.timer = setInterval(() => this.tick(), EVERY_MS);
  }

  /** A loop arrived: a track drawn clears the last problem. */
  arrived(): void {
    this.lastProblem = null;
    this.stop();
  }

  /** Stops the draw under way: the last good loop stays, and so does its document. */
  cancel(): boolean {
    if (!this.host.drawing()) return false;
    this.host.abort();
    this.stop();
    this.revert();
    this.lastProblem = "Drawing the track was cancelled: the loop shown is the last one drawn";
    this.host.message(this.lastProblem);
    this.host.changed();
    return true;
  }

  /**
   * The newest document's loop could not be made (the format's sentence when no attempt was valid): the
   * sentence is shown, and the document goes back to the loop on screen.
   */
  failed(message: string): void {
    this.stop();
    const track = this.host.store.document.track !== null;
    this.lastProblem = track ? `No track: ${message}` : `The loop could not be generated: ${message}`;
    this.host.message(this.lastProblem);
    if (track) this.revert();
    this.host.changed();
  }

  dispose(): void {
    this.stop();
    this.box.remove();
  }

  private revert(): void {
    const { store } = this.host;
    const shown = this.host.shown();
    if (store.document === shown) return;
    // Back to before the change that asked for it; with nothing to go back to (a link's track
    // that cannot be drawn), the track is turned off: the loop shown is the seed's own.
    if (store.canUndo) store.undo();
    else store.dispatch({ type: "setTrack", track: null });
  }

  private tick(): void {
    if (!this.host.drawing()) return this.stop();
    const elapsed = performance.now() - this.since;
    if (elapsed < SHOW_AFTER_MS) return;
    const attempt = this.host.attempt();
    const reached = attempt > 0 ? `attempt ${attempt} of 1 000, ` : "";
    this.words.textContent = `Drawing a track… ${reached}${(elapsed / 1000).toFixed(1)} s (at most 1 000 attempts)`;
    this.box.hidden = false;
  }

  private stop(): void {
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
    this.box.hidden = true;
  }
}
