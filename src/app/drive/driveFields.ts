// The panel's Drive folder: the limits vmax, alat, along, adec (blank: none) and the grip, the
// retimed lap time, the speed profile v(s) and the files of the retimed lap. A limit is read when
// its typing ends: blank clears it (a blank vmax ends retiming), a number from 1e-9 to 1e9 is
// used, anything else is refused with the sentence naming the value and the range and the
// field shows the value in use again. The limits go out whole as one command (setRetime), which
// refuses an inconsistent set (grip=ellipse without alat and along) whole too: nothing is
// half-applied, and Undo takes a change back like any other.

import type GUI from "lil-gui";
import type { Controller } from "lil-gui";
import type { RetimeLimits } from "../../core/index.ts";
import { RETIME_NUMBER_KEYS, isDecimalNumber, retimeValueProblem, type RetimeNumberKey } from "../../core/internal.ts";
import { PHASE_NAMES, SpeedProfilePainter, type Theme } from "../../render/index.ts";
import type { DocumentStore } from "../store/index.ts";
import type { Drive } from "./drive.ts";
import type { DriveFile } from "./driveExports.ts";

export interface DriveFieldsHost {
  readonly store: DocumentStore;
  readonly drive: Drive;
  message(text: string): void;
}

const LABELS: Record<RetimeNumberKey, string> = {
  vmax: "vmax (top speed)",
  alat: "alat (lateral)",
  along: "along (throttle)",
  adec: "adec (braking)",
};
const RANGE = "a number from 1e-9 to 1e9, or blank for none";
const PLOT_HEIGHT = 170;

/** A limit as a field shows it: its shortest decimal, or "" for none. */
function shown(value: number | undefined): string {
  return value === undefined ? "" : String(value);
}

/** Seconds in words, 4 significant digits. */
export function seconds(v: number): string {
  return Math.abs(v) >= 1e6 || Math.abs(v) < 1e-3 ? `${v.toExponential(3)} s` : `${Number(v.toPrecision(4))} s`;
}

export class DriveFields {
  private readonly fields: Record<RetimeNumberKey, string> & { grip: "box" | "ellipse" };
  private readonly controllers: Controller[] = [];
  private readonly lap: HTMLParagraphElement;
  readonly canvas: HTMLCanvasElement;
  private readonly painter: SpeedProfilePainter;
  private size = { width: 0, height: 0, dpr: 0 };

  constructor(
    private readonly folder: GUI,
    private readonly host: DriveFieldsHost,
    save: (file: DriveFile) => void,
  ) {
    this.fields = { vmax: "", alat: "", along: "", adec: "", grip: "box" };
    for (const key of RETIME_NUMBER_KEYS) {
      const c = folder
        .add(this.fields, key)
        .name(LABELS[key])
        .onFinishChange((text: string) => this.commit(key, text));
      c.domElement.title = `${LABELS[key]}: ${RANGE}`;
      c.domElement.classList.add(`drive-${key}`);
      this.controllers.push(c);
    }
    const grip = folder
      .add(this.fields, "grip", { "box (each limit alone)": "box", "friction ellipse": "ellipse" })
      .name("grip")
      .onChange((value: "box" | "ellipse") => this.setGrip(value));
    grip.domElement.classList.add("drive-grip");
    this.controllers.push(grip);
    const actions = {
      none: () => this.dispatch(null),
      retimedCSV: () => save("retimedCSV"),
      retimedJSON: () => save("retimedJSON"),
      crazyflie: () => save("crazyflie"),
      rosPath: () => save("rosPath"),
      rosMultiDOF: () => save("rosMultiDOF"),
      tumRaceline: () => save("tumRaceline"),
    };
    folder.add(actions, "none").name("No limits (own timing)");
    this.lap = document.createElement("p");
    this.lap.className = "gui-hint drive-lap";
    this.lap.setAttribute("aria-live", "polite");
    folder.$children.append(this.lap);
    this.canvas = document.createElement("canvas");
    this.canvas.className = "drive-plot";
    this.canvas.style.width = "100%";
    this.canvas.style.height = `${PLOT_HEIGHT}px`;
    this.canvas.style.display = "block";
    this.canvas.setAttribute("role", "img");
    folder.$children.append(this.canvas);
    const context = this.canvas.getContext("2d");
    if (context === null) throw new Error("no 2D canvas context for the speed profile");
    this.painter = new SpeedProfilePainter(context);
    // The page draws the plot in its next frame (Drive.draw), once the folder is open to show it.
    // (lil-gui shows the children a frame later, animated: again when that ends.)
    folder.onOpenClose((gui) => {
      if (gui === folder && !folder._closed) host.drive.redraw();
    });
    folder.$children.addEventListener("transitionend", () => host.drive.redraw());
    const files = folder.addFolder("Retimed files").close();
    files.add(actions, "retimedCSV").name("Export retimed CSV");
    files.add(actions, "retimedJSON").name("Export retimed JSON");
    files.add(actions, "tumRaceline").name("Export TUM raceline");
    files.add(actions, "rosPath").name("Export ROS 2 Path YAML");
    files.add(actions, "rosMultiDOF").name("Export ROS 2 MultiDOF YAML");
    files.add(actions, "crazyflie").name("Export Crazyflie CSV");
    const hint = document.createElement("p");
    hint.className = "gui-hint";
    hint.textContent =
      "Rows and spacing: the trajectory table's. Retimed files need vmax; Crazyflie is the retimed lap as fitted 7th-order pieces (without limits, and ROS too: the loop's own timing in the lap duration).";
    files.$children.append(hint);
    const about = document.createElement("p");
    about.className = "gui-hint";
    about.textContent =
      "The lap driven as fast as the limits allow: top speed vmax, lateral v²|κ| ≤ alat, throttle along, braking adec (default along). Blank: no limit. Pacing “retimed” moves the point at this pace.";
    folder.$children.append(about);
    this.refresh();
  }

  private dispatch(limits: RetimeLimits | null): void {
    for (const note of this.host.store.dispatch({ type: "setRetime", limits })) this.host.message(note);
    this.refresh();
  }

  /** A limit's typed text, judged once its typing ends. */
  private commit(key: RetimeNumberKey, text: string): void {
    const typed = typeof text === "string" ? text.trim() : "";
    const limits = this.host.store.document.retime;
    const kept = shown(limits?.[key]);
    if (kept === typed) return this.refresh();
    const keeping = `; keeping ${kept === "" ? "none" : kept}`;
    if (typed === "") {
      if (key === "vmax") {
        if (limits !== null)
          this.host.message("vmax cleared: the loop keeps its own timing (Undo brings the limits back)");
        return this.dispatch(null);
      }
      const next: RetimeLimits = { ...limits! };
      delete next[key];
      return this.dispatch(next);
    }
    const value = isDecimalNumber(typed) ? Number(typed) : typed;
    const problem = retimeValueProblem(key, value);
    if (problem !== undefined) {
      this.host.message(`${problem}${keeping}`);
      return this.refresh();
    }
    if (limits === null && key !== "vmax") {
      this.host.message(`${key} waits for a top speed: retiming applies only with vmax, so set vmax first${keeping}`);
      return this.refresh();
    }
    this.dispatch({ ...(limits ?? { vmax: value as number }), [key]: value as number });
  }

  private setGrip(grip: "box" | "ellipse"): void {
    const limits = this.host.store.document.retime;
    if ((limits?.grip ?? "box") === grip) return;
    if (limits === null) {
      this.host.message("grip waits for a top speed: retiming applies only with vmax, so set vmax first; keeping box");
      return this.refresh();
    }
    const next: RetimeLimits = { ...limits, grip };
    if (grip === "box") delete next.grip;
    this.dispatch(next);
  }

  /** The fields show the limits in use, the lap line the retimed lap. */
  refresh(): void {
    const limits = this.host.store.document.retime;
    for (const key of RETIME_NUMBER_KEYS) this.fields[key] = shown(limits?.[key]);
    this.fields.grip = limits?.grip ?? "box";
    for (const c of this.controllers) c.updateDisplay();
    const { drive } = this.host;
    const profile = drive.profile;
    const text =
      limits === null
        ? "No limits: the loop keeps its own timing. Type a top speed vmax to drive it."
        : profile === null
          ? (drive.problem ?? "No retimed lap")
          : `Retimed lap ${seconds(profile.lapTime)} over L = ${Number(profile.length.toPrecision(4))}`;
    this.lap.textContent = text;
    const phases = profile === null ? "" : [...new Set(profile.phases.map((p) => PHASE_NAMES[p.kind]))].join(", ");
    this.canvas.setAttribute(
      "aria-label",
      profile === null ? "Speed profile: none" : `Speed profile v(s) under its ceiling; phases: ${phases}`,
    );
    this.canvas.style.display = profile === null ? "none" : "block";
    if (profile !== null) this.host.drive.redraw();
  }

  /** Draws v(s) with the cursor at arc length s (when the folder is open and the plot shown). */
  draw(s: number, theme: Theme): void {
    const profile = this.host.drive.profile;
    if (profile === null || this.folder._closed || this.canvas.offsetParent === null) return;
    const dpr = window.devicePixelRatio || 1;
    const width = this.canvas.clientWidth,
      height = this.canvas.clientHeight;
    if (width !== this.size.width || height !== this.size.height || dpr !== this.size.dpr) {
      this.size = { width, height, dpr };
      this.painter.resize(this.size);
    }
    this.painter.draw(profile, s, theme);
  }
}
