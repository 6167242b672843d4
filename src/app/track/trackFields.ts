// The panel's Track folder: on/off, width, gap and κ max (a cap that is off until ticked), each
// number field under the one rule (page/numberField.ts, with the format's open lower ends) and sent to
// the store as a command (store/trackEdits.ts), which refuses what cannot be drawn with the
// sentence. Off, the fields keep the values the next track will use. Under them: the verdict
// (attempts and margins, or the condition that fails, or why there is no track), Cancel while a
// draw runs, and the four track files.

import type GUI from "lil-gui";
import type { Controller } from "lil-gui";
import { TRACK_RULES, describeNumberRule, type TrackKeys, type TrackOption } from "../../core/internal.ts";
import { bindNumberField } from "../page/numberField.ts";
import type { DocumentStore } from "../store/index.ts";
import type { TrackFile } from "./trackExports.ts";

export interface TrackFieldsHost {
  readonly store: DocumentStore;
  message(text: string): void;
  /** The verdict in words (trackWords.ts), or the last problem, or "" when not a track. */
  verdict(): string;
  /** Stops a draw under way. */
  cancel(): void;
  save(file: TrackFile): void;
}

/** What the fields start with (the format's example: w = 20, g = 10), until a link or the user says otherwise. */
const START = { width: 20, gap: 10, kmax: 0.05 };

const FILES: readonly [TrackFile, string][] = [
  ["tum-csv", "Export TUM CSV (centre line)"],
  ["ros-map", "Export ROS map (PNG + YAML)"],
  ["track-svg", "Export track SVG (edges)"],
  ["track-json", "Export track JSON"],
];

export class TrackFields {
  private readonly values = { on: false, width: START.width, gap: START.gap, cap: false, kmax: START.kmax };
  private readonly controllers: Controller[] = [];
  private readonly status: HTMLParagraphElement;

  constructor(
    folder: GUI,
    private readonly host: TrackFieldsHost,
  ) {
    const { store } = host;
    const v = this.values;
    this.controllers.push(
      folder
        .add(v, "on")
        .name("track")
        .onChange((on: boolean) => this.say(store.dispatch({ type: "setTrack", track: on ? this.keys() : null }))),
    );
    this.controllers.push(this.numberField(folder, "width", "width w"), this.numberField(folder, "gap", "gap g"));
    this.controllers.push(
      folder
        .add(v, "cap")
        .name("cap κ")
        .onChange((cap: boolean) => this.setOption("kmax", cap ? v.kmax : null)),
      this.numberField(folder, "kmax", "κ max"),
    );
    folder.add({ cancel: () => host.cancel() }, "cancel").name("Cancel drawing");
    for (const [file, label] of FILES) folder.add({ save: () => host.save(file) }, "save").name(label);
    this.status = document.createElement("p");
    this.status.className = "gui-hint track-verdict";
    this.status.setAttribute("aria-live", "polite");
    folder.$children.prepend(this.status);
    this.refresh();
  }

  private numberField(folder: GUI, option: TrackOption, label: string): Controller {
    const { store } = this.host;
    const rule = TRACK_RULES[option];
    const c = folder.add(this.values, option).name(label);
    // A track's draw can take seconds (1 000 attempts at n = 100): it waits for the value to be
    // committed (Enter, leaving the field, the end of a drag) instead of running per keystroke,
    // and so a draw that failed mid-typing is not drawn again by the commit of the same value.
    c.onChange((value: number) => {
      this.values[option] = value;
    });
    bindNumberField(c, {
      rule: () => ({ ...rule, label }),
      current: () => {
        const track = store.document.track;
        if (track === null || (option === "kmax" && track.kmax === undefined)) return this.kept(option);
        return track[option] ?? this.kept(option);
      },
      apply: (value) => {
        // An open rule's lower end comes back as it is: refused here with the rule's words.
        if (rule.open === true && !(value > rule.min)) {
          const allowed = describeNumberRule(rule);
          this.host.message(`${label}: ${value} is out of range; keeping ${this.kept(option)} (allowed: ${allowed})`);
          return;
        }
        this.values[option] = value;
        this.keptValues[option] = value;
        if (option === "kmax" && !this.values.cap) return;
        this.setOption(option, value);
      },
      message: (text) => this.host.message(text),
    });
    return c;
  }

  /** The last value each field applied (what an off track or an unticked cap will use). */
  private readonly keptValues: Record<TrackOption, number> = { ...START };

  private kept(option: TrackOption): number {
    return this.keptValues[option];
  }

  private setOption(option: TrackOption, value: number | null): void {
    this.say(this.host.store.dispatch({ type: "setTrackOption", option, value }));
    this.refresh();
  }

  /** The keys the fields say. */
  private keys(): TrackKeys {
    const k = this.keptValues;
    return this.values.cap ? { width: k.width, gap: k.gap, kmax: k.kmax } : { width: k.width, gap: k.gap };
  }

  private say(notes: readonly string[]): void {
    for (const note of notes) this.host.message(note);
    this.refresh();
  }

  /** The fields show the document's track (or, off, the values kept for the next one), and the verdict. */
  refresh(): void {
    const track = this.host.store.document.track;
    const v = this.values;
    v.on = track !== null;
    if (track !== null) {
      this.keptValues.width = v.width = track.width;
      this.keptValues.gap = v.gap = track.gap;
      v.cap = track.kmax !== undefined;
      if (track.kmax !== undefined) this.keptValues.kmax = v.kmax = track.kmax;
    } else {
      v.width = this.keptValues.width;
      v.gap = this.keptValues.gap;
      v.kmax = this.keptValues.kmax;
    }
    for (const c of this.controllers) c.updateDisplay();
    this.status.textContent = this.host.verdict();
  }
}
