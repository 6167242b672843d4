// The plots panel: x(t) and y(t) with a cursor and the unshifted toggle; speed and curvature
// against t or s; the figures (stats box); the coefficient table.

import { ANALYSIS_SERIES, PlotPainter, type Scene, type Theme } from "../../render/index.ts";
import { StatsBox } from "./statsBox.ts";
import { CoefficientTable } from "./coefficientTable.ts";

export interface PlotsElements {
  plots: HTMLElement;
  plotCanvas: HTMLCanvasElement;
  /** Speed and curvature. */
  analysisCanvas: HTMLCanvasElement;
  /** Checked: speed and curvature against arc length s. */
  againstLength: HTMLInputElement;
  coefficients: HTMLElement;
  stats: HTMLElement;
}

type Size = { width: number; height: number; dpr: number };

export class PlotsPanel {
  readonly painter: PlotPainter;
  readonly analysis: PlotPainter;
  readonly stats: StatsBox;
  /** Where a stat's button sends the tracing point; set by the app. */
  onSeek: (t: number) => void = () => {};
  private readonly table: CoefficientTable;
  private readonly sizes = new Map<HTMLCanvasElement, Size>();
  private readonly observer: ResizeObserver;
  private readonly onAgainst: () => void;

  constructor(
    private readonly el: PlotsElements,
    onResize: () => void,
  ) {
    this.painter = new PlotPainter(context(el.plotCanvas));
    this.analysis = new PlotPainter(context(el.analysisCanvas), ANALYSIS_SERIES);
    this.table = new CoefficientTable(el.coefficients);
    this.stats = new StatsBox(el.stats, (t) => this.onSeek(t));
    const details = el.coefficients.closest("details");
    details?.addEventListener("toggle", () => this.table.render());
    this.onAgainst = () => onResize();
    el.againstLength.addEventListener("change", this.onAgainst);
    this.observer = new ResizeObserver(() => {
      this.measure();
      onResize();
    });
    this.observer.observe(el.plotCanvas);
    this.observer.observe(el.analysisCanvas);
    this.measure();
  }

  private measure(): void {
    const dpr = window.devicePixelRatio || 1;
    for (const [canvas, painter] of [
      [this.el.plotCanvas, this.painter],
      [this.el.analysisCanvas, this.analysis],
    ] as const) {
      const width = canvas.clientWidth,
        height = canvas.clientHeight;
      const last = this.sizes.get(canvas);
      if (last && width === last.width && height === last.height && dpr === last.dpr) continue;
      const size = { width, height, dpr };
      this.sizes.set(canvas, size);
      painter.resize(size);
    }
  }

  setVisible(visible: boolean): void {
    this.el.plots.hidden = !visible;
  }

  get visible(): boolean {
    return !this.el.plots.hidden;
  }

  setScene(scene: Scene): void {
    this.table.setContour(scene.contour);
    this.stats.setContour(scene.contour);
  }

  draw(scene: Scene, t: number, unshifted: boolean, theme: Theme): void {
    if (this.el.plots.hidden) return;
    this.measure();
    if ((this.sizes.get(this.el.plotCanvas)?.width ?? 0) > 0) this.painter.draw(scene, t, { unshifted }, theme);
    if ((this.sizes.get(this.el.analysisCanvas)?.width ?? 0) > 0) {
      const against = this.el.againstLength.checked ? "s" : "t";
      this.analysis.draw(scene, t, { unshifted, against }, theme);
    }
  }

  dispose(): void {
    this.observer.disconnect();
    this.stats.dispose();
    this.el.againstLength.removeEventListener("change", this.onAgainst);
  }
}

function context(canvas: HTMLCanvasElement): CanvasRenderingContext2D {
  const ctx = canvas.getContext("2d");
  if (!ctx) throw new Error("no 2D canvas context for the plots");
  return ctx;
}
