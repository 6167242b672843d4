// The app: wires the document store, the view settings and the playback to the picture, the
// panel, the keys, the pointer, the URL and the exports. Changes arrive through the stores; this
// class reacts to them and draws. Drawing itself is src/render's job.

import type { Box, Generated } from "../core/index.ts";
import { Playback, type Scene, type Viewport } from "../render/index.ts";
import type { EditMode } from "./edit/editMode.ts";
import { Editing } from "./edit/editing.ts";
import { lapDuration } from "./files/tableExports.ts";
import { LegendView } from "./stage/legendView.ts";
import { MarksLegend, placeGuide } from "./page/marksLegend.ts";
import { LoopDescription } from "./page/loopDescription.ts";
import { ExportActions } from "./files/exportActions.ts";
import { bindAppKeys } from "./appKeys.ts";
import { Folds, panelFold, whenPanelShown, type FoldButtons } from "./page/drawer.ts";
import { appInsets } from "./page/layout.ts";
import { Toast, showNotice } from "../ui/notice.ts";
import { AppActions } from "./actions.ts";
import { Panel } from "./panel/panel.ts";
import { Readout } from "./page/readout.ts";
import { bindChrome } from "./page/chrome.ts";
import { PanZoomTool } from "./pointer/panZoom.ts";
import { bindPointer } from "./pointer/tools.ts";
import { LoopSource } from "./stage/loopSource.ts";
import { MorphController } from "./morph/morph.ts";
import { Probe } from "./probe.ts";
import { Drive } from "./drive/drive.ts";
import { TrackControls } from "./track/track.ts";
import { RecordActions } from "./record/actions.ts";
import { Stage, type StageElements } from "./stage/stage.ts";
import { initialViewSettings, type ViewSettings } from "./store/viewSettings.ts";
import { DocumentStore, makeDocument, movesTheLoop, sameDocument, type Change } from "./store/index.ts";
import { Settings } from "./store/settings.ts";
import { UrlWriter, type UrlState } from "./files/url.ts";
import type { Seeds } from "./worker/bridge.ts";

export interface AppElements extends StageElements, FoldButtons {
  readout: HTMLElement;
  /** The canvas's text alternative and the live region that announces a new loop. */
  description: HTMLElement;
  announce: HTMLElement;
  colourLegend: HTMLElement;
  notice: HTMLElement;
  toast: HTMLElement;
  help: HTMLElement;
  helpButton: HTMLElement;
  unshifted: HTMLInputElement;
  guiHost: HTMLElement;
  viaTable: HTMLElement;
  /** The status line and the bar of toggles: what the view keeps clear besides the panel and the plots. */
  status?: HTMLElement;
  compactBar?: HTMLElement;
}

export class App {
  readonly store: DocumentStore;
  readonly settings = new Settings<ViewSettings>(initialViewSettings());
  readonly playback: Playback;
  private readonly loop: LoopSource;
  private readonly stage: Stage;
  /** Built just after the first frame is on screen: its layout would delay that frame. */
  private panel: Panel | null = null;
  private readonly url = new UrlWriter();
  private readonly toast: Toast;
  private readonly legend: LegendView;
  /** What the marks are, under the title (page/marksLegend.ts). */
  private readonly marksLegend: MarksLegend;
  readonly exports: ExportActions;
  readonly morphs: MorphController;
  readonly record: RecordActions;
  readonly drive: Drive;
  readonly track: TrackControls;
  private readonly description: LoopDescription;
  private raf = 0;
  private regeneratePending = false;
  private readonly readout: Readout;
  private readonly editing: Editing;
  /** What is folded or open around the stage, and who chose it. */
  private readonly folds: Folds;
  readonly edit: EditMode;
  /** What the panel and the keys do (actions.ts). */
  readonly actions: AppActions;
  private readonly disposers: (() => void)[] = [];
  private disposed = false;

  constructor(
    private readonly el: AppElements,
    start: UrlState,
    reducedMotion: boolean,
    dark: boolean,
  ) {
    this.store = new DocumentStore(makeDocument(start.params, start.seed, start.viaPoints, start.retime, start.track));
    this.toast = new Toast(el.toast);
    this.loop = new LoopSource(this.store.document, {
      loop: () => this.loopArrived(),
      failed: (text) => this.track.watch.failed(text),
    });
    this.disposers.push(() => this.loop.dispose());
    this.playback = new Playback(!reducedMotion);
    // The loop's room: what the panel, the plots and the rest leave of the stage (page/layout.ts).
    const insets = (vp: Viewport) => appInsets(vp, el, this.panel !== null, this.framedBox());
    this.stage = new Stage(el, dark, { box: () => this.framedBox(), insets }, () => this.requestDraw());
    this.stage.plots.onSeek = (t) => this.actions.scrub(t);
    const refit = () => {
      this.stage.refit();
      this.requestDraw();
    };
    this.folds = new Folds({ root: document.documentElement, ...el }, () => this.panel !== null, refit);
    this.disposers.push(() => this.folds.dispose());
    this.legend = new LegendView(el.colourLegend);
    this.marksLegend = new MarksLegend();
    this.disposers.push(placeGuide(this.marksLegend, el.status, el.compactBar));
    this.exports = new ExportActions({
      generated: () => this.track.fileLoop(this.generated),
      retime: (generated) => this.drive.profileOf(generated.contour),
      settings: () => this.settings.current,
      whenSettled: (then) => this.loop.whenSettled(then),
      canvases: () => {
        this.drawNow(); // the file shows this very moment
        this.stage.painter.finish(); // a large loop's curve may still be stroking over frames
        return this.stage.painter.canvases();
      },
      message: (text) => this.toast.show(text),
    });
    this.morphs = new MorphController({
      store: this.store,
      shownViaPoints: () => this.scene.contour.viaPoints,
      showFrame: (generated, seeds, retime) => this.showFrame(generated, seeds, retime),
      requestDraw: () => this.requestDraw(),
    });
    this.disposers.push(() => this.morphs.dispose());
    this.record = new RecordActions({
      stage: this.stage,
      playback: this.playback,
      scene: () => this.scene,
      box: () => this.framedBox(),
      display: () => this.settings.current.display,
      whenSettled: (then) => this.loop.whenSettled(then),
      message: (text) => this.toast.show(text),
    });
    this.disposers.push(() => this.record.cancel());
    const driving = { store: this.store, playback: this.playback, loop: this.loop, settings: this.settings };
    const redraw = () => (this.readout.update(), this.stage.painter.invalidate(), this.requestDraw());
    this.drive = new Drive({ ...driving, toast: this.toast, changed: redraw }, this.disposers);
    this.track = new TrackControls(this.store, this.loop, el.status, this.toast, this.disposers);
    this.description = new LoopDescription(el.description, el.announce);
    this.disposers.push(() => this.description.dispose());
    this.editing = new Editing({
      store: this.store,
      settings: this.settings,
      stage: this.stage,
      canvas: el.moving,
      tableRoot: el.viaTable,
      scene: () => this.scene,
      message: (text) => this.toast.show(text),
    });
    this.edit = this.editing.mode;
    this.actions = new AppActions({
      store: this.store,
      settings: this.settings,
      playback: this.playback,
      exports: this.exports,
      record: this.record,
      edit: this.edit,
      morphs: this.morphs,
      drive: this.drive,
      stage: this.stage,
      url: this.url,
      status: el.status,
      toast: this.toast,
      notice: el.notice,
      help: el.help,
      panel: () => this.panel,
      shown: () => this.scene.contour,
      requestDraw: () => this.requestDraw(),
    });
    const a = this.actions;
    this.disposers.push(() => a.dispose());
    this.readout = new Readout(el.readout, () => ({
      seed: this.store.document.seed,
      contour: this.scene.contour,
      t: this.playback.t,
      lap: lapDuration(this.generated, this.settings.current.tables),
      driven: this.drive.lapTime,
      pending: this.loop.pending,
    }));
    this.disposers.push(
      bindChrome(el, {
        toggleHelp: (show) => a.toggleHelp(show),
        showLegend: () => this.marksLegend.setVisible(true),
        unshifted: (checked) => this.settings.update({ unshifted: checked }),
        openFile: (file) => void a.openFile(file),
        resize: () => this.stage.resize(),
      }),
      () => this.readout.dispose(),
      () => this.stage.plots.dispose(),
      () => this.url.cancel(),
    );

    this.showLoop();
    this.actions.writeUrl();
    if (start.freshSeed) this.url.flush(); // a first visit gets its seed into the URL at once
    if (start.problems.length > 0) showNotice(el.notice, "This link had values that were corrected:", start.problems);

    this.disposers.push(
      this.store.subscribe((change) => this.documentChanged(change)),
      this.settings.subscribe((next, previous) => this.settingsChanged(next, previous)),
      bindAppKeys(a, this.edit, this.stage, el.notice),
      bindPointer(el.moving, [this.editing.tool, new PanZoomTool(this.stage)]),
    );
    this.stage.resize();
    // The first frame now rather than at the next animation frame. The plots wait for that
    // animation frame (it runs before the first paint, so they appear together); its redraw of
    // the canvas is cheap (cached layers) and it starts the loop.
    this.drawNow(false);
    this.requestDraw();
    this.readout.update();
    // The panel once that frame is painted (the animation frame, then a task after its paint),
    // and on a phone only once its drawer opens.
    const panelFrame = requestAnimationFrame(() => {
      const panelTask = setTimeout(() => {
        // The status line has its text now: the view fits around it as it is.
        this.stage.refit();
        this.requestDraw();
        this.disposers.push(whenPanelShown(document.documentElement, () => this.buildPanel()));
      }, 0);
      this.disposers.push(() => clearTimeout(panelTask));
    });
    this.disposers.push(() => cancelAnimationFrame(panelFrame));
  }

  private buildPanel(): void {
    this.panel = new Panel(this.el.guiHost, this.actions);
    this.track.attach(this.panel.gui);
    this.panel.setPeriod(this.scene.contour.period);
    this.folds.attachPanel(panelFold(this.panel.gui));
    // Fitted to where the panel was expected; refit to where it is (or to the drawer it opened in).
    this.stage.refit();
    this.requestDraw();
  }

  setTheme(dark: boolean): void {
    this.stage.setTheme(dark);
  }

  // ---- reactions to the stores ----

  private documentChanged(change: Change): void {
    if (sameDocument(change.document, change.previous)) return;
    this.morphs.cancel(); // any other change of the loop ends a morph under way
    if (movesTheLoop(change)) this.stage.followLoop();
    this.editing.documentChanged(change.document);
    this.actions.writeUrl();
    this.regeneratePending = true;
    this.requestDraw();
  }

  private settingsChanged(next: Readonly<ViewSettings>, previous: Readonly<ViewSettings>): void {
    if (next.framing !== previous.framing) this.stage.followLoop();
    if (next.editing && !previous.editing && this.morphs.cancel()) this.regeneratePending = true; // edit the document's loop
    if (next.showPlots !== previous.showPlots) this.stage.plots.setVisible(next.showPlots);
    if (this.el.unshifted.checked !== next.unshifted) this.el.unshifted.checked = next.unshifted;
    this.editing.settingsChanged(next, previous);
    if (next.tables !== previous.tables) this.readout.update();
    this.stage.refit();
    this.requestDraw();
  }

  // ---- internals ----

  private get generated(): Generated {
    return this.loop.generated;
  }

  private get scene(): Scene {
    return this.loop.scene;
  }

  private regenerate(): void {
    if (this.loop.update(this.store.document)) this.showLoop();
    else if (this.loop.pending) this.readout.computingSoon();
  }

  /** The worker's loop for the newest document is in. */
  private loopArrived(): void {
    this.showLoop();
    this.readout.arrived();
    this.requestDraw();
  }

  /** The loop source has a new loop: everything that shows it follows. */
  private showLoop(): void {
    // Same phase of the lap: the point keeps its place when the loop changes under it.
    this.playback.rebase(this.scene.contour);
    this.panel?.setPeriod(this.scene.contour.period);
    this.stage.setScene(this.scene);
    this.description.update(this.scene.generated);
    this.editing.sceneChanged();
    this.readout.invalidate();
  }

  /** A morph's frame: shown, not a document (see morph/morph.ts). */
  private showFrame(generated: Generated, seeds: Seeds | null, retime: ((t: number) => number) | null): void {
    const t = this.playback.t;
    this.loop.showFrame(generated, seeds);
    this.playback.rebase(this.scene.contour);
    if (retime !== null) this.playback.seek(retime(t));
    this.stage.setScene(this.scene);
    this.editing.sceneChanged();
  }

  /** The world box the view fits: the loop's own, or the box its via points are drawn from. */
  private framedBox(): Box {
    const p = this.store.document.params;
    if (this.settings.current.framing === "viaBox") return { minX: p.minX, maxX: p.maxX, minY: p.minY, maxY: p.maxY };
    return this.scene.contour.bounds;
  }

  requestDraw(): void {
    if (this.raf === 0 && !this.disposed) this.raf = requestAnimationFrame(this.frame);
  }

  private readonly frame = (now: number): void => {
    this.raf = 0;
    if (this.regeneratePending) {
      this.regeneratePending = false;
      this.regenerate();
    }
    this.morphs.frame(now);
    this.playback.tick(now);
    this.drawNow();
    if (this.readout.tick(now)) this.panel?.updateTime();
    if (this.playback.playing) this.requestDraw();
  };

  private drawNow(plots = true): void {
    const { display, unshifted } = this.settings.current;
    this.legend.update(this.scene.contour, display.colourBy);
    const { randPointCount } = this.scene.generated.params;
    this.marksLegend.update(display, randPointCount, this.settings.current.editing, this.stage.theme);
    this.stage.setPassing(this.morphs.running);
    const shown = this.morphs.frameDisplay(display, this.stage.getViewport().dpr);
    this.stage.draw(this.scene, this.playback.t, shown, unshifted, plots, this.editing.overlay());
    this.drive.draw(this.scene.contour, this.playback.t, this.stage.theme, this.morphs.running);
  }

  /** Stops listening to the page (tests, and a future embedding of the app). */
  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.raf);
    this.raf = 0;
    for (const dispose of this.disposers.splice(0)) dispose();
    this.panel?.dispose();
  }

  /** Draws now what the next frame would (the loop rebuilt first if it changed): for the probe. */
  renderNow(): void {
    if (this.regeneratePending) {
      this.regeneratePending = false;
      this.regenerate();
    }
    this.drawNow();
  }

  /** Read-only views and timings for the browser tests and the render benchmark. */
  probe(): Probe {
    return new Probe({
      store: this.store,
      settings: this.settings,
      playback: this.playback,
      stage: this.stage,
      edit: this.edit,
      canvas: this.el.moving,
      scene: () => this.scene,
      pending: () => this.loop.pending,
      morphs: this.morphs,
      renderNow: () => this.renderNow(),
      togglePlay: () => this.actions.togglePlay(),
      requestDraw: () => this.requestDraw(),
    });
  }
}
