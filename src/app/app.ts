// The app: wires the document store, the view settings and the playback to the picture, the
// panel, the keys, the pointer, the URL and the exports. Changes arrive through the stores; this
// class reacts to them and draws. Drawing itself is src/render's job.

import { generate, randomSeedWord, type Box, type Generated, type ParamName } from "../core/index.ts";
import {
  Playback,
  advanceTime,
  prepareScene,
  type Insets,
  type Pacing,
  type Scene,
  type Viewport,
} from "../render/index.ts";
import { exportCSV, exportJSON, exportPNG, exportSVG } from "./exports.ts";
import { buildHelp } from "./help.ts";
import { bindKeys } from "./keyboard.ts";
import { stageInsets } from "./layout.ts";
import { Toast, hideNotice, showNotice } from "./notice.ts";
import { PANEL_WIDTH, Panel, type PanelHost } from "./panel.ts";
import { PanZoomTool } from "./pointer/panZoom.ts";
import { bindPointer } from "./pointer/tools.ts";
import { copyEmbed, copyLink } from "./share.ts";
import { Stage, type StageElements } from "./stage.ts";
import { initialViewSettings, type ViewSettings } from "./state.ts";
import { DocumentStore, makeDocument, sameDocument, type Change } from "./store/index.ts";
import { Settings } from "./store/settings.ts";
import { UrlWriter, type UrlState } from "./url.ts";

export interface AppElements extends StageElements {
  readout: HTMLElement;
  notice: HTMLElement;
  toast: HTMLElement;
  help: HTMLElement;
  helpButton: HTMLElement;
  unshifted: HTMLInputElement;
  guiHost: HTMLElement;
}

export interface AppSnapshot {
  t: number;
  playing: boolean;
  frames: number;
  seed: string;
  period: number;
  canvas: { width: number; height: number; cssWidth: number; cssHeight: number; dpr: number };
}

/** A change of these parameters moves the loop, so an automatic view refits; r only adds points. */
function movesTheLoop(change: Change): boolean {
  const { document: next, previous } = change;
  if (next.seed !== previous.seed || next.viaPoints !== previous.viaPoints) return true;
  return (Object.keys(next.params) as ParamName[]).some(
    (name) => name !== "randPointCount" && next.params[name] !== previous.params[name],
  );
}

export class App implements PanelHost {
  readonly store: DocumentStore;
  readonly settings = new Settings<ViewSettings>(initialViewSettings());
  private readonly playback: Playback;
  private generated!: Generated;
  private scene!: Scene;
  private readonly stage: Stage;
  /** Built just after the first frame is on screen: its layout would delay that frame. */
  private panel: Panel | null = null;
  private readonly url = new UrlWriter();
  private readonly toast: Toast;
  private raf = 0;
  private regeneratePending = false;
  private lastReadout = -Infinity;
  private readonly disposers: (() => void)[] = [];

  constructor(
    private readonly el: AppElements,
    start: UrlState,
    reducedMotion: boolean,
    dark: boolean,
  ) {
    this.store = new DocumentStore(makeDocument(start.params, start.seed));
    this.playback = new Playback(!reducedMotion);
    this.stage = new Stage(el, dark, { box: () => this.framedBox(), insets: (vp) => this.insets(vp) }, () =>
      this.requestDraw(),
    );
    this.toast = new Toast(el.toast);
    el.unshifted.addEventListener("change", () => this.settings.update({ unshifted: el.unshifted.checked }));
    buildHelp(el.help, () => this.toggleHelp(false));
    el.helpButton.addEventListener("click", () => this.toggleHelp());

    this.regenerate();
    this.url.schedule(this.store.document);
    if (start.freshSeed) this.url.flush(); // a first visit gets its seed into the URL at once
    if (start.problems.length > 0) showNotice(el.notice, "This link had values that were corrected:", start.problems);

    this.disposers.push(
      this.store.subscribe((change) => this.documentChanged(change)),
      this.settings.subscribe((next, previous) => this.settingsChanged(next, previous)),
      bindKeys({
        togglePlay: () => this.togglePlay(),
        newSeed: () => this.newSeed(),
        step: (direction, big) => this.step(direction, big),
        fit: () => this.fit(),
        toggleHelp: () => this.toggleHelp(),
        undo: () => this.undo(),
        redo: () => this.redo(),
        escape: () => {
          this.toggleHelp(false);
          hideNotice(el.notice);
        },
      }),
      bindPointer(el.moving, [new PanZoomTool(this.stage)]),
    );
    const onResize = () => this.stage.resize();
    window.addEventListener("resize", onResize);
    this.disposers.push(() => window.removeEventListener("resize", onResize));
    this.stage.resize();
    // The first frame now rather than at the next animation frame. The plots wait for that
    // animation frame (it runs before the first paint, so they appear together); its redraw of
    // the canvas is cheap (cached layers) and it starts the loop.
    this.drawNow(false);
    this.requestDraw();
    this.updateReadout();
    // The panel once that frame is painted (the animation frame, then a task after its paint).
    requestAnimationFrame(() => setTimeout(() => this.buildPanel(), 0));
  }

  private buildPanel(): void {
    this.panel = new Panel(this.el.guiHost, this);
    this.panel.setPeriod(this.scene.contour.period);
    // Fitted to where the panel was expected; refit to where it is (the same view, normally).
    this.stage.refit();
    this.requestDraw();
  }

  setTheme(dark: boolean): void {
    this.stage.setTheme(dark);
  }

  // ---- reactions to the stores ----

  private documentChanged(change: Change): void {
    if (sameDocument(change.document, change.previous)) return;
    if (movesTheLoop(change)) this.stage.followLoop();
    this.url.schedule(change.document);
    this.regeneratePending = true;
    this.requestDraw();
  }

  private settingsChanged(next: Readonly<ViewSettings>, previous: Readonly<ViewSettings>): void {
    if (next.framing !== previous.framing) this.stage.followLoop();
    if (next.showPlots !== previous.showPlots) this.stage.plots.setVisible(next.showPlots);
    if (this.el.unshifted.checked !== next.unshifted) this.el.unshifted.checked = next.unshifted;
    this.stage.refit();
    this.requestDraw();
  }

  // ---- PanelHost ----

  get playing(): boolean {
    return this.playback.playing;
  }

  get speed(): number {
    return this.playback.speed;
  }

  get pacing(): Pacing {
    return this.playback.pacing;
  }

  get t(): number {
    return this.playback.t;
  }

  setSpeed(speed: number): void {
    this.playback.speed = speed;
  }

  setPacing(pacing: Pacing): void {
    this.playback.pacing = pacing;
  }

  newSeed(): void {
    this.store.dispatch({ type: "setSeed", seed: randomSeedWord(Math.random) });
  }

  undo(): void {
    if (!this.store.undo()) this.message("Nothing to undo");
  }

  redo(): void {
    if (!this.store.redo()) this.message("Nothing to redo");
  }

  togglePlay(): void {
    this.playback.toggle();
    this.panel?.syncPlaying();
    this.requestDraw();
  }

  scrub(t: number): void {
    if (this.playback.playing) this.togglePlay(); // scrubbing means looking: hold the point still
    this.playback.seek(t);
    this.requestDraw();
  }

  fit(): void {
    this.stage.reset();
  }

  exportPNG(): void {
    this.drawNow(); // the file shows this very moment
    exportPNG(this.stage.painter.canvases(), this.generated.seed).catch((error: Error) => this.message(error.message));
  }

  exportSVG(): void {
    this.guard(() => exportSVG(this.generated, this.settings.current));
  }

  exportJSON(): void {
    this.guard(() => exportJSON(this.generated));
  }

  exportCSV(): void {
    this.guard(() => exportCSV(this.generated, this.settings.current));
  }

  copyLink(): void {
    this.url.schedule(this.store.document);
    this.url.flush();
    copyLink(this.store.document, (text) => this.message(text));
  }

  embed(): void {
    copyEmbed(this.store.document, (text) => this.message(text));
  }

  message(text: string): void {
    this.toast.show(text);
  }

  // ---- internals ----

  private guard(run: () => void): void {
    try {
      run();
    } catch (error) {
      this.message(`Export failed: ${(error as Error).message}`);
    }
  }

  private step(direction: -1 | 1, big: boolean): void {
    if (this.playback.playing) this.togglePlay();
    const T = this.scene.contour.stepSize;
    this.playback.seek(this.playback.t + direction * (big ? T : T / 20));
    this.panel?.updateTime();
    this.requestDraw();
  }

  private toggleHelp(show = this.el.help.hidden): void {
    this.el.help.hidden = !show;
  }

  private regenerate(): void {
    const { params, seed } = this.store.document;
    this.generated = generate(params, seed);
    this.scene = prepareScene(this.generated);
    // Same phase of the lap: the point keeps its place when the loop changes under it.
    this.playback.rebase(this.scene.contour);
    this.panel?.setPeriod(this.scene.contour.period);
    this.stage.setScene(this.scene);
    this.lastReadout = -Infinity;
  }

  /** The world box the view fits: the loop's own, or the box its via points are drawn from. */
  private framedBox(): Box {
    const p = this.store.document.params;
    if (this.settings.current.framing === "viaBox") return { minX: p.minX, maxX: p.maxX, minY: p.minY, maxY: p.maxY };
    return this.scene.contour.bounds;
  }

  private insets(viewport: Viewport): Insets {
    // Before the panel exists: where it is going to be (fixed at the top right, PANEL_WIDTH wide).
    const panel = this.panel?.gui.domElement.getBoundingClientRect() ?? {
      width: PANEL_WIDTH,
      left: viewport.width - PANEL_WIDTH,
      right: viewport.width,
    };
    const showPlots = this.settings.current.showPlots && !this.el.plots.hidden;
    return stageInsets(viewport, panel, showPlots ? this.el.plots.getBoundingClientRect() : null);
  }

  requestDraw(): void {
    if (this.raf === 0) this.raf = requestAnimationFrame(this.frame);
  }

  private readonly frame = (now: number): void => {
    this.raf = 0;
    if (this.regeneratePending) {
      this.regeneratePending = false;
      this.regenerate();
    }
    this.playback.tick(now);
    this.drawNow();
    if (now - this.lastReadout > 100) {
      this.lastReadout = now;
      this.updateReadout();
      this.panel?.updateTime();
    }
    if (this.playback.playing) this.requestDraw();
  };

  private drawNow(plots = true): void {
    const { display, unshifted } = this.settings.current;
    this.stage.draw(this.scene, this.playback.t, display, unshifted, plots);
  }

  private updateReadout(): void {
    const c = this.scene.contour;
    const digits = (v: number) => (Math.abs(v) >= 1e6 ? v.toExponential(3) : v.toFixed(2));
    const { seed } = this.store.document;
    this.el.readout.textContent = `seed ${seed} · n = ${c.viaPointCount} · t = ${digits(this.playback.t)} of ${digits(c.period)} · L = ${digits(c.length)}`;
  }

  /** Stops listening to the page (tests, and a future embedding of the app). */
  dispose(): void {
    cancelAnimationFrame(this.raf);
    this.raf = 0;
    for (const dispose of this.disposers.splice(0)) dispose();
    this.panel?.dispose();
  }

  // ---- for tests and the benchmark ----

  snapshot(): AppSnapshot {
    const vp = this.stage.getViewport();
    return {
      t: this.playback.t,
      playing: this.playback.playing,
      frames: this.stage.frames,
      seed: this.store.document.seed,
      period: this.scene.contour.period,
      canvas: {
        width: this.el.stage.width,
        height: this.el.stage.height,
        cssWidth: vp.width,
        cssHeight: vp.height,
        dpr: vp.dpr,
      },
    };
  }

  /** Display options and playback, for the benchmark: through the same paths as the panel. */
  configure(patch: Partial<ViewSettings["display"]> & { playing?: boolean }): void {
    const { playing, ...display } = patch;
    this.settings.update({ display: Object.freeze({ ...this.settings.current.display, ...display }) });
    if (playing !== undefined && playing !== this.playback.playing) this.togglePlay();
    this.requestDraw();
  }

  /**
   * Times `count` full redraws (contour, trail, arrows, plots), each flushed to pixels by a
   * one-pixel read. `cold`: drop the cached layers before each frame.
   */
  benchmark(count: number, cold: boolean): number[] {
    const times: number[] = [];
    const { painter, plots } = this.stage;
    const plotCtx = plots.painter.ctx;
    for (let k = 0; k < count; k++) {
      // One 60 Hz frame's advance at speed 1.
      this.playback.seek(advanceTime(this.scene.contour, this.playback.t, 1 / 60, 1, "time"));
      if (cold) painter.invalidate();
      const started = performance.now();
      this.drawNow();
      painter.flush();
      plotCtx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - started);
    }
    return times;
  }
}
