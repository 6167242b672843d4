// The view tool: wheel zoom (a trackpad pinch arrives as a ctrl-wheel), drag (or one finger) to
// pan, two fingers to pinch-zoom about their midpoint (which also pans as it moves), double-click
// or double tap (tools.ts tells a double tap) to reset. It takes every pointer offered; a third
// finger is held but moves nothing until only two are left.

import { panBy, zoomAt, type View, type Viewport } from "../../render/index.ts";
import type { CanvasPoint, PointerTool } from "./tools.ts";

export interface ViewControl {
  getView(): View;
  getViewport(): Viewport;
  setView(view: View): void;
  reset(): void;
}

/** Zoom factor of one wheel event: pixels, lines or pages of scroll, pinches faster. */
export function wheelZoomFactor(deltaY: number, deltaMode: number, pinch: boolean): number {
  const unit = deltaMode === 1 ? 16 : deltaMode === 2 ? 400 : 1;
  return Math.exp(-deltaY * unit * (pinch ? 0.01 : 0.0015));
}

export class PanZoomTool implements PointerTool {
  private readonly pointers = new Map<number, CanvasPoint>();
  /** Finger distance at the last pinch step; null when fewer than two fingers are down. */
  private pinchDistance: number | null = null;

  constructor(private readonly control: ViewControl) {}

  wheel(event: WheelEvent, at: CanvasPoint): boolean {
    const factor = wheelZoomFactor(event.deltaY, event.deltaMode, event.ctrlKey);
    this.control.setView(zoomAt(this.control.getView(), this.control.getViewport(), factor, at.x, at.y));
    return true;
  }

  down(event: PointerEvent, at: CanvasPoint): boolean {
    this.pointers.set(event.pointerId, at);
    if (this.pointers.size === 2) this.pinchDistance = this.spread();
    return true;
  }

  move(event: PointerEvent, at: CanvasPoint): void {
    const last = this.pointers.get(event.pointerId);
    if (!last) return;
    this.pointers.set(event.pointerId, at);
    const view = this.control.getView();
    if (this.pointers.size === 1) {
      this.control.setView(panBy(view, at.x - last.x, at.y - last.y));
    } else if (this.pointers.size === 2 && this.pinchDistance !== null) {
      const [a, b] = [...this.pointers.values()];
      const distance = this.spread();
      let next = panBy(view, (at.x - last.x) / 2, (at.y - last.y) / 2);
      if (this.pinchDistance > 0) {
        next = zoomAt(
          next,
          this.control.getViewport(),
          distance / this.pinchDistance,
          (a.x + b.x) / 2,
          (a.y + b.y) / 2,
        );
      }
      this.pinchDistance = distance;
      this.control.setView(next);
    }
  }

  up(event: PointerEvent): void {
    this.pointers.delete(event.pointerId);
    // Two left (a third finger lifted): the pinch goes on from where these two are now.
    this.pinchDistance = this.pointers.size === 2 ? this.spread() : null;
  }

  doubleClick(): boolean {
    this.control.reset();
    return true;
  }

  private spread(): number {
    const [a, b] = [...this.pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  }
}
