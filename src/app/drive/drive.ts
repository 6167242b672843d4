// The retimed lap of the loop on screen: the document's Drive limits (docs/format.md's Retiming
// keys) applied to the contour shown, as core's speed profile. Computed when the limits or the
// loop change (the store says which), kept until then; the playback's "retimed" pacing follows
// it, the readout shows its lap time, the Drive folder plots it. A loop that has no retimed lap
// (length 0) gets its sentence, said once, and no profile.

import { retime, type Contour, type Generated, type RetimeLimits, type SpeedProfile } from "../../core/index.ts";
import { setRetimedProfile, type Playback, type Theme } from "../../render/index.ts";
import { sameLimits, type DocumentStore } from "../store/index.ts";
import type { TableSettings } from "../store/viewSettings.ts";
import { saveDriveFile, type DriveFile } from "./driveExports.ts";

export interface DriveHost {
  readonly store: DocumentStore;
  readonly playback: Playback;
  /** Where a sentence for the user goes. */
  readonly toast: { show(text: string): void };
  /** The profile or the limits changed: redraw, refresh what shows them. */
  changed(): void;
  /** The loop source: the newest document's loop, once whenSettled says it exists. */
  readonly loop: { readonly generated: Generated; whenSettled(then: () => void): void };
  /** The trajectory table's rows and spacing, and its lap duration. */
  readonly settings: { readonly current: { readonly tables: Readonly<TableSettings> } };
}

/** What shows the profile: the Drive folder, once the panel is built. */
export interface DriveView {
  refresh(): void;
  draw(s: number, theme: Theme): void;
}

export class Drive {
  private contour: Contour | null = null;
  private current: SpeedProfile | null = null;
  private why: string | null = null;
  private readonly unsubscribe: () => void;
  private view: DriveView | null = null;

  /** `disposers`: where the Drive puts its own dispose (the app's list, run when it stops). */
  constructor(
    private readonly host: DriveHost,
    disposers: (() => void)[] = [],
  ) {
    this.unsubscribe = host.store.subscribe((change) => {
      if (!sameLimits(change.document.retime, change.previous.retime)) this.update();
    });
    disposers.push(() => this.dispose());
  }

  /** The limits in use (the document's); null: the loop keeps its own timing. */
  get limits(): Readonly<RetimeLimits> | null {
    return this.host.store.document.retime;
  }

  /** The retimed lap of the loop shown; null without limits or when it has none. */
  get profile(): SpeedProfile | null {
    return this.current;
  }

  /** Why the loop shown has no retimed lap under the limits (null: it has one, or no limits are set). */
  get problem(): string | null {
    return this.why;
  }

  /** The retimed lap of `contour` (computed now when it is new): what its files carry. */
  profileOf(contour: Contour): SpeedProfile | null {
    this.show(contour);
    return this.current;
  }

  /** The seconds of one retimed lap, or null. */
  get lapTime(): number | null {
    return this.current?.lapTime ?? null;
  }

  /** The Drive folder shows the profile from now on. */
  attach(view: DriveView): void {
    this.view = view;
    view.refresh();
  }

  /** Asks for a frame: the plot is drawn in it (the folder opened, the profile changed). */
  redraw(): void {
    this.host.changed();
  }

  /**
   * A frame of the loop shown: its retimed lap (computed when the loop is new, not while a morph
   * passes through loops that are no document's) and the plot's cursor at the tracing point.
   */
  draw(contour: Contour, t: number, theme: Theme, passing = false): void {
    if (!passing) this.show(contour);
    if (this.view === null || this.current === null || contour !== this.contour) return;
    this.view.draw(contour.lengthAt(t), theme);
  }

  /** Saves one of the Drive files of the newest document's loop; a failure is said, never thrown. */
  save(file: DriveFile): void {
    const { host } = this;
    host.loop.whenSettled(() => {
      try {
        host.toast.show(saveDriveFile(file, host.loop.generated, this.limits, { ...host.settings.current.tables }));
      } catch (error) {
        host.toast.show(`Export failed: ${(error as Error).message}`);
      }
    });
  }

  /** A new loop is on screen. */
  show(contour: Contour): void {
    if (contour === this.contour) return;
    this.contour = contour;
    this.update();
  }

  private update(): void {
    const limits = this.limits;
    if (this.contour === null) return;
    const before = this.current;
    const hadProblem = this.why;
    this.current = null;
    this.why = null;
    if (limits !== null) {
      try {
        this.current = retime(this.contour, limits);
      } catch (error) {
        this.why = (error as Error).message;
      }
    }
    this.host.playback.profile = this.current;
    setRetimedProfile(this.contour, this.current);
    if (this.why !== null && this.why !== hadProblem) this.host.toast.show(this.why);
    if (before !== this.current || hadProblem !== this.why) {
      this.view?.refresh();
      this.host.changed();
    }
  }

  dispose(): void {
    this.unsubscribe();
    this.host.playback.profile = null;
  }
}
