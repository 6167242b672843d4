// The lil-gui panel. lil-gui binds to plain field objects that belong to the panel; a change
// goes out as a command to the document store, a patch to the view settings or a call to the
// playback, and the fields are refreshed from those when they change. Every number field is
// read by one rule (page/numberField.ts): out of range, the nearest allowed value with a
// sentence naming the range; not a number, nothing changes, also said.

import GUI, { type Controller, type NumberController } from "lil-gui";
import { LIMITS, type ContourParams } from "../../core/index.ts";
import { SPEED_RANGE, type DisplayOptions, type Pacing, type Playback } from "../../render/index.ts";
import { TableFields, type TableFieldsHost } from "./tableFields.ts";
import { ContourFields } from "./contourFields.ts";
import { bindNumberField } from "../page/numberField.ts";
import { deviceWords } from "../page/device.ts";
import type { EditMode } from "../edit/editMode.ts";
import type { ExportActions } from "../files/exportActions.ts";
import { addMorphFields, type MorphFieldsHost } from "../morph/morphFields.ts";
import type { RecordActions } from "../record/actions.ts";
import { addRecordFolder } from "../record/folder.ts";
import type { Drive } from "../drive/drive.ts";
import { DriveFields } from "../drive/driveFields.ts";
import { SVG_HINT } from "../files/exports.ts";
import { PANEL_WIDTH } from "../page/layout.ts";
import type { ViewSettings } from "../store/viewSettings.ts";
import type { DocumentStore } from "../store/index.ts";
import type { Settings } from "../store/settings.ts";

export interface PanelHost extends TableFieldsHost, MorphFieldsHost {
  readonly exports: ExportActions;
  readonly record: RecordActions;
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  /** Read for what the fields show; speed and pacing are set on it directly. */
  readonly playback: Playback;
  readonly edit: EditMode;
  /** The retimed lap: the Drive folder's limits, plot and files. */
  readonly drive: Drive;
  togglePlay(): void;
  scrub(t: number): void;
  newSeed(): void;
  /** Morphs the loop on screen into the next seed's. */
  morph(): void;
  undo(): void;
  redo(): void;
  fit(): void;
  openJSON(): void;
  copyLink(): void;
  embed(): void;
  message(text: string): void;
}

/** The curve's width in CSS px. */
const LINE_WIDTH = { label: "line width", min: 0.5, max: 6 } as const;
/** The evenly spaced CSV's points (the export's own limit). */
const CSV_COUNT = { label: "evenly spaced m", min: 1, max: 100_000, integer: true } as const;

function hint(folder: GUI, text: string): void {
  const p = document.createElement("p");
  p.className = "gui-hint";
  p.textContent = text;
  folder.$children.append(p);
}

type DisplayFlag = { [K in keyof DisplayOptions]: DisplayOptions[K] extends boolean ? K : never }[keyof DisplayOptions];

const DISPLAY_FLAGS: readonly [DisplayFlag, string][] = [
  ["viaPoints", "via points"],
  ["viaNumbers", "via point numbers"],
  ["viaBox", "via-point box"],
  ["colourSegments", "colour segments"],
  ["randomPoints", "random points"],
  ["naivePoints", "naive sample in t"],
  ["tracer", "tracing point"],
  ["velocity", "velocity arrow"],
  ["acceleration", "acceleration arrow"],
];

export class Panel {
  readonly gui: GUI;
  private readonly controllers: Controller[] = [];
  private readonly params: ContourParams;
  private readonly seed: { seed: string };
  private readonly playback: { speed: number; pacing: Pacing; t: number };
  private readonly display: DisplayOptions;
  private readonly view: ViewSettings;
  private readonly playController: Controller;
  private readonly tController: Controller;
  private readonly undoController: Controller;
  private readonly redoController: Controller;
  /** Delete and re-randomise name the via point they act on. */
  private readonly deleteController: Controller;
  private readonly rerandomiseController: Controller;
  private readonly unsubscribe: (() => void)[];
  private readonly tables: TableFields;
  private readonly contour: ContourFields;

  constructor(
    container: HTMLElement,
    private readonly host: PanelHost,
  ) {
    const { store, settings } = host;
    this.params = { ...store.document.params };
    this.seed = { seed: store.document.seed };
    this.playback = { speed: host.playback.speed, pacing: host.playback.pacing, t: host.playback.t };
    this.display = { ...settings.current.display };
    this.view = { ...settings.current };
    // lil-gui's stylesheet comes bundled (main.ts), not injected: the app then runs under a strict CSP.
    this.gui = new GUI({ container, title: "Quintic Loops", width: PANEL_WIDTH, injectStyles: false });
    const buttons = {
      newSeed: () => host.newSeed(),
      undo: () => host.undo(),
      redo: () => host.redo(),
      play: () => host.togglePlay(),
      fit: () => host.fit(),
      png: () => host.exports.png(),
      svg: () => host.exports.svg(),
      json: () => host.exports.json(),
      csv: () => host.exports.csv(),
      open: () => host.openJSON(),
      link: () => host.copyLink(),
      embed: () => host.embed(),
      deletePoint: () => host.edit.deleteSelected(),
      rerandomise: () => host.edit.rerandomiseSelected(),
      reset: () => host.edit.resetToSeed(),
    };

    const contour = this.gui.addFolder("Contour (seed document's constants)");
    this.contour = new ContourFields(contour, this.params, host);
    this.controllers.push(...this.contour.controllers);

    const seed = this.gui.addFolder("Seed");
    const seedController = seed
      .add(this.seed, "seed")
      .name("seed")
      .onFinishChange((value: string) => this.say(store.dispatch({ type: "setSeed", seed: value })));
    seedController.domElement.title = `any text of ${LIMITS.minSeedLength} to ${LIMITS.maxSeedLength} characters`;
    this.controllers.push(seedController);
    seed.add(buttons, "newSeed").name("New seed (N)");
    addMorphFields(seed, host);
    this.undoController = seed.add(buttons, "undo").name("Undo (Ctrl+Z)");
    this.redoController = seed.add(buttons, "redo").name("Redo (Ctrl+Shift+Z)");
    seed.add(buttons, "link").name("Copy link");
    seed.add(buttons, "embed").name("Embed");

    const edit = this.gui.addFolder("Edit");
    this.controllers.push(
      edit
        .add(this.view, "editing")
        .name("Edit mode (E)")
        .onChange(() => host.edit.toggle()),
    );
    this.deleteController = edit.add(buttons, "deletePoint").name("Delete point (Del)");
    this.rerandomiseController = edit.add(buttons, "rerandomise").name("Re-randomise point (R)");
    edit.add(buttons, "reset").name("Reset to seed");
    hint(edit, deviceWords().editHint);

    const anim = this.gui.addFolder("Animation");
    this.playController = anim.add(buttons, "play");
    // Steps for the slider and the arrow keys only ("false"): typed values are not snapped silently.
    const speed = (anim.add(this.playback, "speed", SPEED_RANGE.min, SPEED_RANGE.max) as NumberController).step(
      0.05,
      false,
    );
    speed.name("speed (laps / 12 s)").onChange((v: number) => (host.playback.speed = v));
    bindNumberField(speed, {
      rule: () => ({ label: "speed (laps / 12 s)", min: SPEED_RANGE.min, max: SPEED_RANGE.max }),
      current: () => host.playback.speed,
      apply: (v) => (host.playback.speed = v),
      message: (text) => host.message(text),
    });
    this.tController = anim
      .add(this.playback, "t", 0, 1, 0.001)
      .name("t")
      .decimals(2)
      .onChange((v: number) => host.scrub(v));
    bindNumberField(this.tController, {
      rule: () => ({ label: "t", min: 0, max: host.period() }),
      current: () => host.playback.t,
      apply: (v) => host.scrub(v),
      message: (text) => host.message(text),
    });
    const pacings = {
      "by t (real, uneven speed)": "time",
      "by arc length (constant speed)": "length",
      "retimed (the Drive limits)": "retimed",
    };
    anim
      .add(this.playback, "pacing", pacings)
      .name("pacing")
      .onChange((v: Pacing) => {
        host.playback.pacing = v;
        if (v === "retimed" && host.drive.profile === null)
          host.message("Pacing retimed follows the Drive limits: until a top speed vmax is set, the point moves by t");
      });

    const drive = this.gui.addFolder("Drive").close();
    drive.domElement.classList.add("drive-folder");
    host.drive.attach(new DriveFields(drive, host, (file) => host.drive.save(file)));

    const display = this.gui.addFolder("Display").close();
    const setDisplay = (patch: Partial<DisplayOptions>) =>
      settings.update({ display: Object.freeze({ ...settings.current.display, ...patch }) });
    const modes = { "whole curve + fading trail": "trail", "pen: draw behind the point": "pen" };
    this.controllers.push(
      display
        .add(this.display, "mode", modes)
        .name("drawing")
        .onChange((mode: DisplayOptions["mode"]) => setDisplay({ mode })),
      display
        .add(this.view, "framing", { "whole contour": "contour", "via-point box": "viaBox" })
        .name("frame")
        .onChange((framing: ViewSettings["framing"]) => settings.update({ framing })),
    );
    display.add(buttons, "fit").name("Fit view (F)");
    this.controllers.push(
      display
        .add(this.display, "colourBy", {
          "one colour": "none",
          "speed |v|": "speed",
          "curvature κ": "curvature",
          "retimed speed (Drive)": "retimed",
        })
        .name("colour by")
        .onChange((colourBy: DisplayOptions["colourBy"]) => setDisplay({ colourBy })),
    );
    for (const [flag, label] of DISPLAY_FLAGS) {
      this.controllers.push(
        display
          .add(this.display, flag)
          .name(label)
          .onChange((on: boolean) => setDisplay({ [flag]: on })),
      );
    }
    const lineWidth = (display.add(this.display, "lineWidth", LINE_WIDTH.min, LINE_WIDTH.max) as NumberController)
      .step(0.25, false)
      .name(LINE_WIDTH.label)
      .onChange((lineWidth: number) => setDisplay({ lineWidth }));
    bindNumberField(lineWidth, {
      rule: () => LINE_WIDTH,
      current: () => settings.current.display.lineWidth,
      apply: (lineWidth) => setDisplay({ lineWidth }),
      message: (text) => host.message(text),
    });
    this.controllers.push(
      lineWidth,
      display
        .add(this.view, "showPlots")
        .name("plots and coefficients")
        .onChange((showPlots: boolean) => settings.update({ showPlots })),
    );
    hint(
      display,
      "Red: random points uniform in arc length (the seed's method). Amber: the same numbers spent uniformly in t, bunched where the point moves slowly.",
    );

    const exp = this.gui.addFolder("Export");
    exp.add(buttons, "png").name("Export PNG");
    exp.add(buttons, "svg").name("Export SVG");
    exp.add(buttons, "json").name("Export JSON");
    exp.add(buttons, "csv").name("Export CSV");
    exp.add(buttons, "open").name("Open file…");
    this.controllers.push(
      exp
        .add(this.view, "csvKind", { "random points": "random", "evenly spaced points": "even" })
        .name("CSV points")
        .onChange((csvKind: ViewSettings["csvKind"]) => settings.update({ csvKind })),
      this.csvCountField(exp),
      exp
        .add(this.view, "csvLink")
        .name("CSV with link")
        .onChange((csvLink: boolean) => settings.update({ csvLink })),
    );
    addRecordFolder(this.gui.addFolder("Record").close(), host.record);
    const analysis = this.gui.addFolder("Analysis").close();
    this.tables = new TableFields(analysis, exp, host);
    hint(
      analysis,
      "Speed and curvature are plotted under x(t), y(t); the figures (extremes, crossings) are beside them, each a button to the place. The lap duration rescales the trajectory table's time.",
    );
    hint(
      exp,
      `PNG: the canvas at device resolution. ${SVG_HINT}. JSON: the whole state, identical for the same link. Every file carries its loop: Open file… (or drop a file on the page) reads a JSON, SVG, PNG, WebM, MP4, GIF or linked CSV back. CSV: x, y, t, s.`,
    );

    // Mid-typing changes are the panel's own echo: refreshing then would rewrite the field being typed in.
    this.unsubscribe = [
      store.subscribe((change) => {
        if (change.finished) this.refresh();
      }),
      settings.subscribe(() => this.refresh()),
    ];
    this.setPeriod(1);
    this.syncPlaying();
    this.refresh();
  }

  private csvCountField(folder: GUI): Controller {
    const { settings } = this.host;
    const c = (folder.add(this.view, "csvCount", CSV_COUNT.min, CSV_COUNT.max) as NumberController)
      .step(1, false)
      .name(CSV_COUNT.label)
      .onChange((csvCount: number) => settings.update({ csvCount }));
    bindNumberField(c, {
      rule: () => CSV_COUNT,
      current: () => settings.current.csvCount,
      apply: (csvCount) => settings.update({ csvCount }),
      message: (text) => this.host.message(text),
    });
    return c;
  }

  private say(notes: readonly string[]): void {
    for (const note of notes) this.host.message(note);
  }

  /** The fields show the values in use. */
  refresh(): void {
    const { store, settings } = this.host;
    Object.assign(this.params, store.document.params);
    this.seed.seed = store.document.seed;
    Object.assign(this.display, settings.current.display);
    Object.assign(this.view, settings.current);
    for (const c of this.controllers) c.updateDisplay();
    this.tables.refresh();
    this.contour.refresh();
    this.undoController.enable(store.canUndo);
    this.redoController.enable(store.canRedo);
    // The point they act on, by number: a keyboard user knows which one goes before pressing.
    const selected = settings.current.editing ? settings.current.selected : null;
    const which = selected === null ? "point" : `point ${selected}`;
    this.deleteController.name(`Delete ${which} (Del)`);
    this.rerandomiseController.name(`Re-randomise ${which} (R)`);
  }

  setPeriod(period: number): void {
    (this.tController.min(0).max(period) as NumberController).step(period / 10_000, false);
    this.updateTime();
  }

  updateTime(): void {
    this.playback.t = this.host.playback.t;
    this.tController.updateDisplay();
  }

  syncPlaying(): void {
    this.playController.name(this.host.playback.playing ? "Pause (space)" : "Play (space)");
  }

  dispose(): void {
    for (const stop of this.unsubscribe) stop();
    this.gui.destroy();
  }
}
