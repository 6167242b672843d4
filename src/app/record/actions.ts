// The panel's Record buttons: the chosen size and frame rate, and one recording at a time. The
// recorder, its dialog and the encoders load on the first click, so the app's first load does
// not carry them.

import type { Box } from "../../core/index.ts";
import type { DisplayOptions, Playback, Scene, Theme, View, Viewport } from "../../render/index.ts";
import type { RecordFormat, RecordFps, RecordSize } from "../../render/record/plan.ts";
import type { RecordRequest } from "../../render/record/request.ts";

export interface RecordHost {
  readonly stage: { getView(): View; getViewport(): Viewport; readonly theme: Theme };
  readonly playback: Pick<Playback, "speed" | "pacing" | "profile">;
  /** The newest document's loop (read once it is settled). */
  scene(): Scene;
  /** What a fitted view frames (the Display "frame" choice). */
  box(): Box;
  display(): Readonly<DisplayOptions>;
  /** Runs `then` once the newest document's loop exists. */
  whenSettled(then: () => void): void;
  message(text: string): void;
}

export class RecordActions {
  /** What the panel's fields bind to. */
  readonly choice: { size: RecordSize; fps: RecordFps } = { size: "720p", fps: 30 };
  private running: AbortController | null = null;
  private done: Promise<void> = Promise.resolve();

  constructor(private readonly host: RecordHost) {}

  get busy(): boolean {
    return this.running !== null;
  }

  /** Records one lap as `format` and downloads it; a second click while one runs is refused. */
  record(format: RecordFormat): void {
    if (this.running !== null) {
      this.host.message("A recording is already running: cancel it first");
      return;
    }
    const controller = new AbortController();
    this.running = controller;
    this.host.whenSettled(() => {
      this.done = import("./session.ts")
        .then(({ runRecording }) =>
          runRecording(
            this.request(),
            format,
            controller.signal,
            () => this.cancel(),
            (text) => this.host.message(text),
          ),
        )
        .catch((error: Error) => this.host.message(`Recording failed: ${error.message}`))
        .finally(() => {
          if (this.running === controller) this.running = null;
        });
    });
  }

  /** The loop and how it is shown, now. */
  private request(): RecordRequest {
    const { stage, playback } = this.host;
    return {
      scene: this.host.scene(),
      view: stage.getView(),
      viewport: stage.getViewport(),
      box: this.host.box(),
      options: this.host.display(),
      theme: stage.theme,
      speed: playback.speed,
      pacing: playback.pacing,
      profile: playback.profile,
      linkBase: location.href,
      ...this.choice,
    };
  }

  /** Stops the recording under way, if any: nothing is downloaded. */
  cancel(): void {
    this.running?.abort();
  }

  /** Resolves when the current recording (if any) has ended. */
  settled(): Promise<void> {
    return this.done;
  }
}
