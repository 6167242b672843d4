// The control bar's contents, loaded with the first `controls` (lazy.ts): play/pause, new seed,
// speed and Record, put into the bar that controls.ts keeps in the dock. Plain DOM in the shadow
// root, so the widget needs no GUI library; text only ever goes in as textContent.

import { SPEED_RANGE } from "../../render/time/pacing.ts";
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

export class ControlBar {
  readonly #play: HTMLButtonElement;
  readonly #speed: HTMLInputElement;
  readonly record: RecordLapControl;

  /**
   * Fills `bar` and puts Record's panel into `dock`; `lap()`: the loop as shown now, for Record;
   * `link`: the app link, covered with the bar while Record's panel is open.
   */
  constructor(host: ControlsHost, lap: () => WidgetLap | null, bar: HTMLElement, link: HTMLElement, dock: HTMLElement) {
    this.#play = button("Pause", "Play or pause the tracing point", () => host.togglePlay());
    const seed = button("New seed", "Draw a new random seed", () => host.newSeed());
    const speed = (this.#speed = document.createElement("input"));
    speed.type = "range";
    speed.min = String(SPEED_RANGE.min);
    speed.max = String(SPEED_RANGE.max);
    speed.step = "0.05";
    speed.title = "Speed (laps per 12 s)";
    speed.setAttribute("aria-label", "Speed");
    speed.addEventListener("input", () => host.setSpeed(Number(speed.value)));
    this.record = new RecordLapControl(lap, () => [bar, link]);
    bar.append(this.#play, seed, speed, this.record.button);
    dock.append(...this.record.elements);
  }

  show(controls: boolean, playing: boolean, speed: number): void {
    if (!controls) this.record.cancel();
    this.#play.textContent = playing ? "Pause" : "Play";
    this.#play.setAttribute("aria-pressed", String(playing));
    if (Number(this.#speed.value) !== speed) this.#speed.value = String(speed);
  }
}
