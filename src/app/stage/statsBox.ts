// The figures of core's contourStats beside the plots: L, the bounding box, the extremes of
// speed, acceleration, jerk and curvature, the smallest radius and the self-crossings. Each
// extreme is a button that moves the tracing point to where it happens. Stats cost up to a
// second at n = 10 000, so they are worked out only while the box is open, and once a change
// has settled (a drag sends a scene every frame).

import { contourStats, type Contour, type ContourStats, type Extreme } from "../../core/index.ts";

/** Wait after the last change before working the figures out (ms). */
const SETTLE_MS = 200;

type ExtremeName = "maxSpeed" | "minSpeed" | "maxAcceleration" | "maxJerk" | "maxCurvature" | "minRadius";

const EXTREMES: readonly [ExtremeName, string][] = [
  ["maxSpeed", "max speed"],
  ["minSpeed", "min speed"],
  ["maxAcceleration", "max |acceleration|"],
  ["maxJerk", "max |jerk|"],
  ["maxCurvature", "max |curvature|"],
  ["minRadius", "min radius of curvature"],
];

export function formatFigure(v: number): string {
  if (v === Infinity) return "∞";
  if (v === 0 || !Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(3);
  return String(Number(v.toPrecision(5)));
}

export class StatsBox {
  private contour: Contour | null = null;
  private shown: Contour | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private readonly details: HTMLDetailsElement | null;
  private readonly onToggle = () => this.schedule(0);

  constructor(
    private readonly root: HTMLElement,
    private readonly seek: (t: number) => void,
  ) {
    this.details = root.closest("details");
    this.details?.addEventListener("toggle", this.onToggle);
  }

  private get open(): boolean {
    return this.details === null || this.details.open;
  }

  setContour(contour: Contour): void {
    this.contour = contour;
    this.schedule(SETTLE_MS);
  }

  private schedule(wait: number): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    if (!this.open || this.contour === this.shown) return;
    this.timer = setTimeout(() => {
      this.timer = null;
      this.render();
    }, wait);
  }

  /** Works the figures out now (the box open or not): what a test or a caller that waits wants. */
  render(): void {
    const contour = this.contour;
    if (contour === null) return;
    this.shown = contour;
    this.root.replaceChildren(this.table(contour, contourStats(contour)));
  }

  private table(contour: Contour, stats: ContourStats): HTMLElement {
    const list = document.createElement("dl");
    list.className = "stats";
    const row = (label: string, value: Node | string) => {
      const dt = document.createElement("dt");
      dt.textContent = label;
      const dd = document.createElement("dd");
      dd.append(value);
      list.append(dt, dd);
    };
    const b = stats.bounds;
    row("length L", formatFigure(stats.length));
    row("lap time n·T", formatFigure(stats.period));
    row(
      "bounding box",
      `x ${formatFigure(b.minX)} … ${formatFigure(b.maxX)}, y ${formatFigure(b.minY)} … ${formatFigure(b.maxY)}`,
    );
    for (const [name, label] of EXTREMES) row(label, this.extremeButton(stats[name], label, contour));
    row("self-crossings", stats.selfIntersections === null ? "more than 100 000" : String(stats.selfIntersections));
    return list;
  }

  private extremeButton(extreme: Extreme, label: string, contour: Contour): HTMLElement {
    const button = document.createElement("button");
    button.type = "button";
    button.className = "stat-seek";
    button.dataset.t = String(extreme.t);
    button.textContent = `${formatFigure(extreme.value)} at t = ${formatFigure(extreme.t)}, s = ${formatFigure(extreme.s)}`;
    button.title = `Move the tracing point to where the ${label} happens`;
    button.addEventListener("click", () => {
      // The figures are of the loop they were worked out for: after a change they wait for the new ones.
      if (this.shown === contour) this.seek(extreme.t);
    });
    return button;
  }

  dispose(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.details?.removeEventListener("toggle", this.onToggle);
  }
}
