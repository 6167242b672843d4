// The plots panel: x(t) and y(t) with a cursor, the unshifted toggle, and the coefficient table.

import { PlotPainter, type Scene, type Theme } from "../render/index.ts";
import { CoefficientTable } from "./coefTable.ts";

export class PlotsPanel {
  readonly painter: PlotPainter;
  private readonly table: CoefficientTable;
  private size = { width: 0, height: 0, dpr: 0 };
  private readonly observer: ResizeObserver;

  constructor(
    private readonly root: HTMLElement,
    private readonly canvas: HTMLCanvasElement,
    tableRoot: HTMLElement,
    onResize: () => void,
  ) {
    const ctx = canvas.getContext("2d");
    if (!ctx) throw new Error("no 2D canvas context for the plots");
    this.painter = new PlotPainter(ctx);
    this.table = new CoefficientTable(tableRoot);
    const details = tableRoot.closest("details");
    details?.addEventListener("toggle", () => this.table.render());
    this.observer = new ResizeObserver(() => {
      this.measure();
      onResize();
    });
    this.observer.observe(canvas);
    this.measure();
  }

  private measure(): void {
    const width = this.canvas.clientWidth,
      height = this.canvas.clientHeight,
      dpr = window.devicePixelRatio || 1;
    if (width === this.size.width && height === this.size.height && dpr === this.size.dpr) return;
    this.size = { width, height, dpr };
    this.painter.resize(this.size);
  }

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
  }

  get visible(): boolean {
    return !this.root.hidden;
  }

  setScene(scene: Scene): void {
    this.table.setContour(scene.contour);
  }

  draw(scene: Scene, t: number, unshifted: boolean, theme: Theme): void {
    if (this.root.hidden || this.size.width === 0) return;
    this.measure();
    this.painter.draw(scene, t, { unshifted }, theme);
  }

  dispose(): void {
    this.observer.disconnect();
  }
}
