// The optional small panel (play/pause, new seed, speed, record) and the "Open in app" link:
// plain DOM in the shadow root, so the widget needs no GUI library. Text only ever goes in as
// textContent.

import { SPEED_RANGE } from "../render/index.ts";
import { RecordLapControl, type WidgetLap } from "./recordLap.ts";

export interface ControlsHost {
  togglePlay(): void;
  newSeed(): void;
  setSpeed(speed: number): void;
}

function button(label: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement("button");
  b.type = "button";
  b.textContent = label;
  b.title = title;
  b.addEventListener("click", onClick);
  return b;
}

export class Controls {
  /** The bottom strip holding both: the link wraps above the bar when a narrow frame has no room. */
  readonly dock: HTMLDivElement;
  readonly bar: HTMLDivElement;
  readonly link: HTMLAnchorElement;
  private readonly play: HTMLButtonElement;
  private readonly speed: HTMLInputElement;
  readonly record: RecordLapControl;

  /** `lap()`: the loop as shown now, for Record. */
  constructor(host: ControlsHost, lap: () => WidgetLap | null) {
    this.bar = document.createElement("div");
    this.bar.className = "bar";
    this.bar.setAttribute("part", "controls");
    this.bar.hidden = true;
    this.play = button("Pause", "Play or pause the tracing point", () => host.togglePlay());
    const seed = button("New seed", "Draw a new random seed", () => host.newSeed());
    this.speed = document.createElement("input");
    this.speed.type = "range";
    this.speed.min = String(SPEED_RANGE.min);
    this.speed.max = String(SPEED_RANGE.max);
    this.speed.step = "0.05";
    this.speed.title = "Speed (laps per 12 s)";
    this.speed.setAttribute("aria-label", "Speed");
    this.speed.addEventListener("input", () => host.setSpeed(Number(this.speed.value)));
    this.record = new RecordLapControl(lap, () => [this.bar, this.link]);
    this.bar.append(this.play, seed, this.speed, this.record.button);

    this.link = document.createElement("a");
    this.link.className = "app-link";
    this.link.setAttribute("part", "app-link");
    this.link.textContent = "Open in app";
    this.link.target = "_blank";
    this.link.rel = "noopener";

    this.dock = document.createElement("div");
    this.dock.className = "dock";
    this.dock.append(this.bar, this.link, ...this.record.elements);
  }

  show(controls: boolean, playing: boolean, speed: number): void {
    this.bar.hidden = !controls;
    if (!controls) this.record.cancel();
    this.play.textContent = playing ? "Pause" : "Play";
    this.play.setAttribute("aria-pressed", String(playing));
    if (Number(this.speed.value) !== speed) this.speed.value = String(speed);
  }

  setLink(href: string | null): void {
    this.link.hidden = href === null;
    if (href === null) this.link.removeAttribute("href");
    else this.link.href = href;
  }
}
