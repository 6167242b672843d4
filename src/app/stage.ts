// The stage: the painter over the three stacked canvases, the plots beside them, and the view.
// The view follows the loop (refitted whenever the loop or the room for it changes) until the
// user pans or zooms; fit() hands it back to the loop.

import type { Box } from "../core/index.ts";
import {
  ContourPainter,
  fitView,
  layerContexts,
  themeFor,
  type DisplayOptions,
  type Insets,
  type Scene,
  type Theme,
  type View,
  type Viewport,
} from "../render/index.ts";
import { PlotsPanel } from "./plotsPanel.ts";
import type { ViewControl } from "./pointer/panZoom.ts";

export interface StageElements {
  /** Stacked canvases: the curve (opaque), the marks, the moving parts (on top, takes input). */
  stage: HTMLCanvasElement;
  marks: HTMLCanvasElement;
  moving: HTMLCanvasElement;
  plots: HTMLElement;
  plotCanvas: HTMLCanvasElement;
  coefficients: HTMLElement;
}

/** What the view fits: a world box, inside the viewport less the room that panels take. */
export interface Framing {
  box(): Box;
  insets(viewport: Viewport): Insets;
}

/** Loop margin around the fitted box, as a fraction of its size. */
const FIT_MARGIN = 0.05;

export class Stage implements ViewControl {
  readonly painter: ContourPainter;
  readonly plots: PlotsPanel;
  private view: View = { cx: 0, cy: 0, scale: 1 };
  private followsLoop = true;
  private theme: Theme;
  private framesDrawn = 0;

  constructor(
    private readonly el: StageElements,
    dark: boolean,
    private readonly framing: Framing,
    private readonly requestDraw: () => void,
  ) {
    this.theme = themeFor(dark);
    this.painter = new ContourPainter(layerContexts(el.stage, el.marks, el.moving));
    this.plots = new PlotsPanel(el.plots, el.plotCanvas, el.coefficients, requestDraw);
  }

  get frames(): number {
    return this.framesDrawn;
  }

  setTheme(dark: boolean): void {
    this.theme = themeFor(dark);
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

  /** Refits the view when it follows the loop. */
  refit(): void {
    if (!this.followsLoop) return;
    const viewport = this.painter.getViewport();
    this.view = fitView(this.framing.box(), viewport, FIT_MARGIN, this.framing.insets(viewport));
  }

  resize(): void {
    const canvas = this.el.stage;
    this.painter.resize({ width: canvas.clientWidth, height: canvas.clientHeight, dpr: window.devicePixelRatio || 1 });
    this.refit();
    this.requestDraw();
  }

  draw(scene: Scene, t: number, options: Readonly<DisplayOptions>, unshifted: boolean, plots = true): void {
    this.painter.draw({ scene, view: this.view, t, options, theme: this.theme });
    if (plots) this.plots.draw(scene, t, unshifted, this.theme);
    if (this.framesDrawn++ === 0) performance.mark("quintic:first-frame");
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
}
