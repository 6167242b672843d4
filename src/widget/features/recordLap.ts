// The widget's Record button (issue 11): one lap of the loop as it is shown, drawn frame by frame
// from t by the recorder the app uses too (src/render/record/), saved as WebM where WebCodecs
// encodes video, or as GIF. A small panel in the shadow root offers the formats, then shows the
// progress with Cancel (Escape cancels too). The recorder and its encoders load on the first
// recording, so a page that never records does not download them.

import { saveBlob } from "../../render/file/download.ts";
import {
  fitView,
  type DisplayOptions,
  type Pacing,
  type Scene,
  type Theme,
  type Viewport,
} from "../../render/index.ts";
import type { RecordRequest } from "../../render/record/request.ts";

/** The loop as the widget shows it now: what a recording is made from. */
export interface WidgetLap {
  scene: Scene;
  /** The widget's own size (CSS px) and the screen's device pixels per CSS pixel. */
  viewport: Viewport;
  options: Readonly<DisplayOptions>;
  theme: Theme;
  speed: number;
  pacing: Pacing;
  /** The address the file's link starts from ("Open in app"'s, issue 20); absent: the query alone. */
  linkBase?: string;
}

/** A recording's width at most (device px): a large widget on a dense screen stays 720p-ish. */
export const MAX_RECORD_WIDTH = 1280;
const FPS = 30;
/** The loop's margin in the file: the stage's own, without the widget's bar and legend insets. */
const FIT_MARGIN = 0.05;

type WidgetFormat = "webm" | "gif";
const FORMAT_NAMES: Readonly<Record<WidgetFormat, string>> = { webm: "WebM", gif: "GIF" };

/** The recording of `lap`: the widget's size × devicePixelRatio, no wider than MAX_RECORD_WIDTH. */
export function widgetRecordRequest(lap: WidgetLap): RecordRequest {
  const { width, height } = lap.viewport;
  const dpr = Math.min(lap.viewport.dpr, MAX_RECORD_WIDTH / Math.max(1, width));
  const viewport = { width, height, dpr };
  const box = lap.scene.contour.bounds;
  return { ...lap, viewport, view: fitView(box, viewport, FIT_MARGIN), box, size: "view", fps: FPS };
}

/** WebM needs WebCodecs here (MediaRecorder would take the lap's real time): else GIF alone. */
function formatsHere(): WidgetFormat[] {
  return typeof VideoEncoder === "function" ? ["webm", "gif"] : ["gif"];
}

function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  text = "",
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  el.className = className;
  el.textContent = text;
  return el;
}

function button(label: string, onClick: () => void): HTMLButtonElement {
  const b = element("button", "", label);
  b.type = "button";
  b.addEventListener("click", onClick);
  return b;
}

/** The Record button in the bar and its panel above it (a sibling of the bar in the dock). */
export class RecordLapControl {
  readonly button: HTMLButtonElement;
  readonly panel: HTMLDivElement;
  private readonly title = element("div", "record-title");
  private readonly choices = element("div", "record-row");
  private readonly progressRow = element("div", "record-row");
  private readonly progress = element("progress", "record-progress");
  private readonly status = element("span", "record-status");
  private readonly close: HTMLButtonElement;
  /** Said to screen readers: started, saved, cancelled, failed. (Not .visually-hidden: that is the description.) */
  private readonly announce = element("div", "record-live");
  private running: AbortController | null = null;

  /**
   * `lap()`: the loop as shown now (null before the first one); `covered`: what the panel takes
   * the place of (the bar and the link), inert and hidden while it is open, so that nothing
   * focusable lies beneath it.
   */
  constructor(
    private readonly lap: () => WidgetLap | null,
    private readonly covered: () => readonly HTMLElement[],
  ) {
    this.button = button("Record", () => this.open());
    this.button.title = "Record one lap as a video or GIF";
    this.button.setAttribute("aria-expanded", "false");

    this.panel = element("div", "record");
    this.panel.hidden = true;
    this.panel.id = "record-panel";
    this.panel.setAttribute("role", "group");
    this.panel.setAttribute("part", "record");
    this.title.id = "record-title";
    this.panel.setAttribute("aria-labelledby", this.title.id);
    this.button.setAttribute("aria-controls", this.panel.id);
    this.progress.setAttribute("aria-labelledby", this.title.id);
    this.progress.max = 1;
    this.progress.value = 0;
    this.close = button("Cancel", () => this.cancel());
    this.progressRow.append(this.status);
    this.panel.append(this.title, this.progress, this.choices, this.progressRow);
    this.panel.addEventListener("keydown", (event) => {
      if (event.key !== "Escape") return;
      event.preventDefault();
      event.stopPropagation();
      this.cancel();
    });
    this.announce.setAttribute("aria-live", "polite");
  }

  /** Both for the dock: the panel and the hidden announcements. */
  get elements(): readonly HTMLElement[] {
    return [this.panel, this.announce];
  }

  /** The panel with the formats this browser can record. */
  private open(): void {
    if (this.running !== null || !this.panel.hidden) return;
    this.title.textContent = "Record one lap";
    this.progress.hidden = true;
    this.status.textContent = "";
    const formats = formatsHere().map((format) => button(FORMAT_NAMES[format], () => this.record(format)));
    this.close.textContent = "Close";
    this.choices.replaceChildren(...formats, this.close);
    this.choices.hidden = false;
    this.progressRow.hidden = true;
    this.show(true);
    formats[0].focus();
  }

  private show(open: boolean): void {
    const focused = (this.panel.getRootNode() as Partial<DocumentOrShadowRoot>).activeElement ?? null;
    const hadFocus = focused !== null && this.panel.contains(focused);
    this.panel.hidden = !open;
    this.button.setAttribute("aria-expanded", String(open));
    for (const el of this.covered()) el.inert = open;
    if (!open && hadFocus && this.button.isConnected) this.button.focus();
  }

  /** Stops the recording under way (nothing is saved), or closes the panel. */
  cancel(): void {
    if (this.running !== null) this.running.abort();
    else if (!this.panel.hidden) this.show(false);
  }

  private record(format: WidgetFormat): void {
    const lap = this.lap();
    if (lap === null || this.running !== null) return;
    const controller = new AbortController();
    this.running = controller;
    const name = FORMAT_NAMES[format];
    this.title.textContent = `Recording ${name} (one lap)`;
    this.progress.hidden = false;
    this.progress.max = 1;
    this.progress.value = 0;
    this.status.textContent = "Preparing…";
    this.close.textContent = "Cancel";
    this.progressRow.append(this.close);
    this.progressRow.hidden = false;
    this.choices.hidden = true;
    this.close.focus();
    this.announce.textContent = `Recording ${name}`;
    const request = widgetRecordRequest(lap);
    import("../../render/record/recorder.ts")
      .then(({ recordLap }) =>
        recordLap(
          request,
          format,
          (done, total) => {
            this.progress.max = Math.max(1, total);
            this.progress.value = done;
            this.status.textContent = `Frame ${done} of ${total}`;
          },
          controller.signal,
        ),
      )
      .then((result) => {
        if (result === null) {
          this.finish("Recording cancelled");
          return;
        }
        saveBlob(result.name, result.blob, this.panel.getRootNode() as ParentNode);
        this.finish(`Saved ${result.name}`);
      })
      .catch((error: unknown) => {
        const message = `Recording failed: ${error instanceof Error ? error.message : String(error)}`;
        this.running = null;
        this.announce.textContent = message;
        // The failure stays on the panel until it is closed.
        this.title.textContent = `Recording ${name} failed`;
        this.progress.hidden = true;
        this.status.textContent = message;
        this.close.textContent = "Close";
        this.close.focus();
      });
  }

  private finish(message: string): void {
    this.running = null;
    this.announce.textContent = message;
    this.show(false);
  }
}
