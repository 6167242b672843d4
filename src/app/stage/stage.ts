// The stage: the painter over the three stacked canvases, the plots beside them, and the view.
// The view follows the loop (refitted whenever the loop or the room for it changes) until the
// user pans or zooms; fit() hands it back to the loop.

import type { Box } from "../../core/index.ts";
import {
  ContourPainter,
  fitView,
  layerContexts,
  panBy,
  themeFor,
  zoomAt,
  type DisplayOptions,
  type EditOverlay,
  type Insets,
  type Scene,
  type Theme,
  type View,
  type Viewport,
} from "../../render/index.ts";
import { PlotsPanel, type PlotsElements } from "./plotsPanel.ts";
import type { ViewControl } from "../pointer/panZoom.ts";

export interface StageElements extends PlotsElements {
  /** Stacked canvases: the curve (opaque), the marks, the moving parts (on top, takes input). */
  stage: HTMLCanvasElement;
  marks: HTMLCanvasElement;
  moving: HTMLCanvasElement;
}

/** What the view fits: a world box, inside the viewport less the room that panels take. */
export interface Framing {
  box(): Box;
  insets(viewport: Viewport): Insets;
}

/** How often the plots follow a drag (ms): about ten times a second. */
const PLOT_DRAG_MS = 100;

/** A plot redraw dearer than this (ms) would make a drag's frames uneven: the plots wait for its end. */
const LIVE_PLOT_MS = 8;

/** Loop margin around the fitted box, as a fraction of its size. */
const FIT_MARGIN = 0.05;

export class Stage implements ViewControl {
  readonly painter: ContourPainter;
  readonly plots: PlotsPanel;
  private view: View = { cx: 0, cy: 0, scale: 1 };
  private followsLoop = true;
  /** A drag under way: an automatic view holds still until it ends (holdView). */
  private held = false;
  /** The loop shown is a passing frame (a morph's): the plots wait for the morph's end. */
  private passing = false;
  private currentTheme: Theme;
  private framesDrawn = 0;
  private plotted: Scene | null = null;
  private plottedAt = -Infinity;
  /** ms the last redraw of the plots' curves took. */
  private plotCost = 0;

  constructor(
    private readonly el: StageElements,
    dark: boolean,
    private readonly framing: Framing,
    private readonly requestDraw: () => void,
  ) {
    this.currentTheme = themeFor(dark);
    this.painter = new ContourPainter(layerContexts(el.stage, el.marks, el.moving));
    this.plots = new PlotsPanel(el, requestDraw);
  }

  get frames(): number {
    return this.framesDrawn;
  }

  /** The colours the stage draws with now. */
  get theme(): Theme {
    return this.currentTheme;
  }

  setTheme(dark: boolean): void {
    this.currentTheme = themeFor(dark);
    this.requestDraw();
  }

  setScene(scene: Scene): void {
    this.plots.setScene(scene);
    this.refit();
  }

  /** The loop moved or its framing changed: an automatic view follows it. */
  followLoop(): void {
    this.followsLoop = true;
  }

  /**
   * While a via point or a handle is dragged the view holds still, even one that follows the
   * loop: refitted at every step, the same mouse step would mean more world units each time and
   * the grabbed mark would run from the cursor. It catches up when the drag ends.
   */
  holdView(hold: boolean): void {
    this.held = hold;
    if (hold) return;
    this.refit();
    this.requestDraw();
  }

  /** A morph under way (true) or over: its frames pass by, and the plots keep to their own pace. */
  setPassing(passing: boolean): void {
    this.passing = passing;
  }

  /** Refits the view when it follows the loop (not while it is held for a drag). */
  refit(): void {
    if (!this.followsLoop || this.held) return;
    const viewport = this.painter.getViewport();
    this.view = fitView(this.framing.box(), viewport, FIT_MARGIN, this.framing.insets(viewport));
  }

  resize(): void {
    const canvas = this.el.stage;
    this.painter.resize({ width: canvas.clientWidth, height: canvas.clientHeight, dpr: window.devicePixelRatio || 1 });
    this.refit();
    this.requestDraw();
  }

  draw(
    scene: Scene,
    t: number,
    options: Readonly<DisplayOptions>,
    unshifted: boolean,
    plots = true,
    edit: EditOverlay | null = null,
  ): void {
    this.painter.draw({ scene, view: this.view, t, options, theme: this.currentTheme, edit });
    // A large loop's curve takes a few frames to stroke (so that none of them blocks the page).
    if (this.painter.unfinished) this.requestDraw();
    if (plots) {
      const shown = this.plotScene(scene, edit);
      const started = performance.now();
      this.plots.draw(shown.scene, t, unshifted, this.currentTheme);
      if (shown.fresh) {
        // Rasterized now, to count what they truly cost (the same work, done at this frame's end anyway).
        this.plots.painter.ctx.getImageData(0, 0, 1, 1);
        this.plotCost = performance.now() - started;
      }
    }
    if (this.framesDrawn++ === 0) performance.mark("quintic:first-frame");
  }

  /**
   * The loop the plots show. During a drag they follow at most every PLOT_DRAG_MS, or four times
   * what redrawing them took, whichever is longer: their curves cost more than the canvas's whole
   * drag frame in a software rasterizer; when one redraw costs more than LIVE_PLOT_MS (a large
   * loop) they wait for the drag's end, which brings them up to date.
   * A morph's frames are on screen for a fraction of a second each: the plots keep the loop they
   * show (its cursor still moving) until the morph is over.
   */
  private plotScene(scene: Scene, edit: EditOverlay | null): { scene: Scene; fresh: boolean } {
    const now = performance.now();
    const wait = Math.max(PLOT_DRAG_MS, 4 * this.plotCost);
    if (this.passing && this.plotted !== null) return { scene: this.plotted, fresh: false };
    if (edit?.live && this.plotted !== null && (this.plotCost > LIVE_PLOT_MS || now - this.plottedAt < wait))
      return { scene: this.plotted, fresh: false };
    const fresh = this.plotted !== scene;
    if (fresh) {
      this.plotted = scene;
      this.plottedAt = now;
    }
    return { scene, fresh };
  }

  // ---- ViewControl, for the pan/zoom tool ----

  getView(): View {
    return this.view;
  }

  getViewport(): Viewport {
    return this.painter.getViewport();
  }

  setView(view: View): void {
    this.view = view;
    this.followsLoop = false;
    this.requestDraw();
  }

  reset(): void {
    this.followLoop();
    this.refit();
    this.requestDraw();
  }

  // ---- the keys' zoom and pan ----

  /** Zooms about the middle of the view (> 1: closer). */
  zoomBy(factor: number): void {
    const viewport = this.getViewport();
    this.setView(zoomAt(this.view, viewport, factor, viewport.width / 2, viewport.height / 2));
  }

  /** Looks further right (dx > 0) or up (dy > 0) by fractions of the view's width and height. */
  panByFraction(dx: number, dy: number): void {
    const viewport = this.getViewport();
    this.setView(panBy(this.view, -dx * viewport.width, dy * viewport.height));
  }
}
