// The app: owns the state, regenerates on change, runs the animation loop and routes the
// panel, keyboard, pointer, URL and exports to it. Drawing is src/render's job.

import {
  ORDERED_PAIRS,
  PARAM_SPEC,
  embedSnippets,
  generate,
  randomSeedWord,
  toQuery,
  type Generated,
  type ParamName,
} from "../core/index.ts";
import {
  ContourPainter,
  advanceTime,
  fitView,
  prepareScene,
  themeFor,
  wrapTime,
  type Insets,
  type Scene,
  type Theme,
  type View,
  type Viewport,
} from "../render/index.ts";
import { exportCSV, exportJSON, exportPNG, exportSVG } from "./exports.ts";
import { buildHelp } from "./help.ts";
import { bindPointer } from "./interaction.ts";
import { bindKeys } from "./keyboard.ts";
import { Toast, hideNotice, showNotice } from "./notice.ts";
import { PANEL_WIDTH, Panel, type PanelHost } from "./panel.ts";
import { PlotsPanel } from "./plotsPanel.ts";
import { initialState, type AppState } from "./state.ts";
import { UrlWriter, shareUrl, type UrlState } from "./url.ts";

export interface AppElements {
  /** Stacked canvases: the curve (opaque), the marks, the moving parts (on top, takes input). */
  stage: HTMLCanvasElement;
  marks: HTMLCanvasElement;
  moving: HTMLCanvasElement;
  readout: HTMLElement;
  notice: HTMLElement;
  toast: HTMLElement;
  help: HTMLElement;
  helpButton: HTMLElement;
  plots: HTMLElement;
  plotCanvas: HTMLCanvasElement;
  unshifted: HTMLInputElement;
  coefficients: HTMLElement;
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

export class App implements PanelHost {
  readonly state: AppState;
  private generated!: Generated;
  private scene!: Scene;
  private view: View = { cx: 0, cy: 0, scale: 1 };
  private viewAuto = true;
  private theme: Theme;
  private readonly painter: ContourPainter;
  private readonly plots: PlotsPanel;
  /** Built just after the first frame is on screen: its layout would delay that frame. */
  private panel: Panel | null = null;
  private readonly url = new UrlWriter();
  private readonly toast: Toast;
  private raf = 0;
  private lastTime: number | null = null;
  private regeneratePending = false;
  private lastReadout = -Infinity;
  private frames = 0;

  constructor(
    private readonly el: AppElements,
    start: UrlState,
    reducedMotion: boolean,
    dark: boolean,
  ) {
    this.state = initialState(start.params, start.seed, reducedMotion);
    this.theme = themeFor(dark);
    const context = (canvas: HTMLCanvasElement, alpha: boolean) => {
      const ctx = canvas.getContext("2d", { alpha });
      if (!ctx) throw new Error("this browser gives no 2D canvas context");
      return ctx;
    };
    this.painter = new ContourPainter({
      curve: context(el.stage, false),
      marks: context(el.marks, true),
      moving: context(el.moving, true),
    });
    this.toast = new Toast(el.toast);
    this.plots = new PlotsPanel(el.plots, el.plotCanvas, el.coefficients, () => this.requestDraw());
    el.unshifted.addEventListener("change", () => {
      this.state.unshifted = el.unshifted.checked;
      this.requestDraw();
    });
    buildHelp(el.help, () => this.toggleHelp(false));
    el.helpButton.addEventListener("click", () => this.toggleHelp());

    this.regenerate();
    if (start.freshSeed) this.url.flush(); // a first visit gets its seed into the URL at once
    if (start.problems.length > 0) showNotice(el.notice, "This link had values that were corrected:", start.problems);

    bindKeys({
      togglePlay: () => this.togglePlay(),
      newSeed: () => this.newSeed(),
      step: (direction, big) => this.step(direction, big),
      fit: () => this.fit(),
      toggleHelp: () => this.toggleHelp(),
      escape: () => {
        this.toggleHelp(false);
        hideNotice(el.notice);
      },
    });
    bindPointer(el.moving, {
      getView: () => this.view,
      getViewport: () => this.painter.getViewport(),
      setView: (view) => {
        this.view = view;
        this.viewAuto = false;
        this.requestDraw();
      },
      reset: () => this.fit(),
    });
    window.addEventListener("resize", () => this.resize());
    this.resize();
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
    if (this.viewAuto) this.fitNow();
    this.requestDraw();
  }

  setTheme(dark: boolean): void {
    this.theme = themeFor(dark);
    this.requestDraw();
  }

  // ---- PanelHost ----

  setParam(name: ParamName, value: number, finished: boolean): string | null {
    const params = this.state.params;
    if (params[name] === value) return null;
    const crossed = ORDERED_PAIRS.filter(
      ([lo, hi]) => (lo === name ? value : params[lo]) > (hi === name ? value : params[hi]),
    );
    // Typing "1200" passes through "1": moving the partner bound then would lose its value for
    // good. Keep the previous contour until the typing ends and the order can be enforced.
    if (!finished && crossed.length > 0) return null;
    params[name] = value;
    let moved: string | null = null;
    for (const [lo, hi] of crossed) {
      // Keep the pair ordered by moving the partner, never the value just typed.
      const other = name === lo ? hi : lo;
      params[other] = value;
      moved = `${PARAM_SPEC[other].seedName} moved to ${value} so that ${PARAM_SPEC[lo].seedName} ≤ ${PARAM_SPEC[hi].seedName}`;
    }
    if (name !== "randPointCount") this.viewAuto = true;
    this.scheduleRegenerate();
    return moved;
  }

  setSeed(seed: string): void {
    if (seed === this.state.seed) return;
    this.state.seed = seed;
    this.viewAuto = true;
    this.panel?.refreshParams();
    this.scheduleRegenerate();
  }

  newSeed(): void {
    this.setSeed(randomSeedWord(Math.random));
  }

  togglePlay(): void {
    this.state.playing = !this.state.playing;
    this.panel?.syncPlaying();
    this.requestDraw();
  }

  scrub(t: number): void {
    if (this.state.playing) this.togglePlay(); // scrubbing means looking: hold the point still
    this.state.t = wrapTime(t, this.scene.contour.period);
    this.requestDraw();
  }

  displayChanged(refit: boolean): void {
    if (refit) this.viewAuto = true;
    this.plots.setVisible(this.state.showPlots);
    if (this.viewAuto) this.fitNow();
    this.requestDraw();
  }

  fit(): void {
    this.viewAuto = true;
    this.fitNow();
    this.requestDraw();
  }

  exportPNG(): void {
    this.drawNow(); // the file shows this very moment
    exportPNG(this.painter.canvases(), this.generated.seed).catch((error: Error) => this.message(error.message));
  }

  exportSVG(): void {
    this.guard(() => exportSVG(this.generated, this.state));
  }

  exportJSON(): void {
    this.guard(() => exportJSON(this.generated));
  }

  exportCSV(): void {
    this.guard(() => exportCSV(this.generated, this.state));
  }

  copyLink(): void {
    this.url.schedule(this.state.params, this.state.seed);
    this.url.flush();
    const link = shareUrl(this.state.params, this.state.seed);
    const fallback = () => this.message(`Copy this link: ${link}`);
    if (!navigator.clipboard) return fallback();
    navigator.clipboard.writeText(link).then(() => this.message("Link copied"), fallback);
  }

  /** Copies both ways to embed the current loop: the widget's script tag and an iframe. */
  embed(): void {
    const { script, iframe } = embedSnippets(toQuery(this.state.params, this.state.seed), location.href);
    const text = `${script}\n\n${iframe}\n`;
    const fallback = () => this.message(`Copy these snippets: ${text}`);
    if (!navigator.clipboard) return fallback();
    navigator.clipboard
      .writeText(text)
      .then(() => this.message("Embed snippets copied: a script tag and an iframe"), fallback);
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
    if (this.state.playing) this.togglePlay();
    const T = this.scene.contour.stepSize;
    this.state.t = wrapTime(this.state.t + direction * (big ? T : T / 20), this.scene.contour.period);
    this.panel?.updateTime();
    this.requestDraw();
  }

  private toggleHelp(show = this.el.help.hidden): void {
    this.el.help.hidden = !show;
  }

  private scheduleRegenerate(): void {
    this.regeneratePending = true;
    this.requestDraw();
  }

  private regenerate(): void {
    const old = this.scene?.contour;
    const phase = old && old.period > 0 ? this.state.t / old.period : 0;
    this.generated = generate(this.state.params, this.state.seed);
    this.scene = prepareScene(this.generated);
    const { period } = this.scene.contour;
    // Same phase of the lap: the point keeps its place when the loop changes under it.
    this.state.t = wrapTime(phase * period, period);
    this.panel?.setPeriod(period);
    this.plots.setScene(this.scene);
    if (this.viewAuto) this.fitNow();
    this.url.schedule(this.state.params, this.state.seed);
    this.lastReadout = -Infinity;
  }

  private resize(): void {
    const canvas = this.el.stage;
    const viewport: Viewport = {
      width: canvas.clientWidth,
      height: canvas.clientHeight,
      dpr: window.devicePixelRatio || 1,
    };
    this.painter.resize(viewport);
    if (this.viewAuto) this.fitNow();
    this.requestDraw();
  }

  /** Room the panels take at the canvas edges, when the screen is wide enough to spare it. */
  private insets(viewport: Viewport): Insets {
    const insets = { top: 48, right: 0, bottom: 0, left: 0 };
    // Before the panel exists: where it is going to be (fixed at the top right, PANEL_WIDTH wide).
    const gui = this.panel?.gui.domElement.getBoundingClientRect() ?? {
      width: PANEL_WIDTH,
      left: viewport.width - PANEL_WIDTH,
    };
    if (gui.width > 0 && gui.left > viewport.width / 2) insets.right = viewport.width - gui.left + 8;
    if (this.state.showPlots && !this.el.plots.hidden) {
      const plots = this.el.plots.getBoundingClientRect();
      if (plots.width > 0) insets.left = plots.right + 8;
    }
    if (viewport.width - insets.left - insets.right < 0.45 * viewport.width) {
      insets.left = insets.right = 0;
    }
    return insets;
  }

  private fitNow(): void {
    const viewport = this.painter.getViewport();
    const p = this.state.params;
    const box =
      this.state.framing === "viaBox"
        ? { minX: p.minX, maxX: p.maxX, minY: p.minY, maxY: p.maxY }
        : this.scene.contour.bounds;
    this.view = fitView(box, viewport, 0.05, this.insets(viewport));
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
    if (this.state.playing) {
      const dt = this.lastTime === null ? 0 : Math.min(0.1, (now - this.lastTime) / 1000);
      this.state.t = advanceTime(this.scene.contour, this.state.t, dt, this.state.speed, this.state.pacing);
      this.lastTime = now;
    } else {
      this.lastTime = null;
    }
    this.drawNow();
    if (now - this.lastReadout > 100) {
      this.lastReadout = now;
      this.updateReadout();
      this.panel?.updateTime();
    }
    if (this.state.playing) this.requestDraw();
  };

  private drawNow(plots = true): void {
    this.painter.draw({
      scene: this.scene,
      view: this.view,
      t: this.state.t,
      options: this.state.display,
      theme: this.theme,
    });
    if (plots) this.plots.draw(this.scene, this.state.t, this.state.unshifted, this.theme);
    if (this.frames++ === 0) performance.mark("quintic:first-frame");
  }

  private updateReadout(): void {
    const c = this.scene.contour;
    const digits = (v: number) => (Math.abs(v) >= 1e6 ? v.toExponential(3) : v.toFixed(2));
    this.el.readout.textContent = `seed ${this.state.seed} · n = ${c.viaPointCount} · t = ${digits(this.state.t)} of ${digits(c.period)} · L = ${digits(c.length)}`;
  }

  // ---- for tests and the benchmark ----

  snapshot(): AppSnapshot {
    const vp = this.painter.getViewport();
    return {
      t: this.state.t,
      playing: this.state.playing,
      frames: this.frames,
      seed: this.state.seed,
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

  /** Display options and playback, for the benchmark. */
  configure(patch: Partial<AppState["display"]> & { playing?: boolean }): void {
    const { playing, ...display } = patch;
    Object.assign(this.state.display, display);
    if (playing !== undefined && playing !== this.state.playing) this.togglePlay();
    this.requestDraw();
  }

  /**
   * Times `count` full redraws (contour, trail, arrows, plots), each flushed to pixels by a
   * one-pixel read. `cold`: drop the cached layers before each frame.
   */
  benchmark(count: number, cold: boolean): number[] {
    const times: number[] = [];
    const plotCtx = this.plots.painter.ctx;
    for (let k = 0; k < count; k++) {
      // One 60 Hz frame's advance at speed 1.
      this.state.t = advanceTime(this.scene.contour, this.state.t, 1 / 60, 1, "time");
      if (cold) this.painter.invalidate();
      const started = performance.now();
      this.drawNow();
      this.painter.flush();
      plotCtx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - started);
    }
    return times;
  }
}
