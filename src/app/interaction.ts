// Zoom and pan on the canvas: wheel (a trackpad pinch arrives as a ctrl-wheel), two-finger
// pinch, drag, and double-click to reset.

import { panBy, zoomAt, type View, type Viewport } from "../render/index.ts";

export interface ViewControl {
  getView(): View;
  getViewport(): Viewport;
  setView(view: View): void;
  reset(): void;
}

export function bindPointer(canvas: HTMLCanvasElement, control: ViewControl): void {
  const pointers = new Map<number, { x: number; y: number }>();
  let pinch: { distance: number } | null = null;

  canvas.addEventListener(
    "wheel",
    (event) => {
      event.preventDefault();
      const unit = event.deltaMode === 1 ? 16 : event.deltaMode === 2 ? 400 : 1;
      const factor = Math.exp(-event.deltaY * unit * (event.ctrlKey ? 0.01 : 0.0015));
      const r = canvas.getBoundingClientRect();
      control.setView(
        zoomAt(control.getView(), control.getViewport(), factor, event.clientX - r.left, event.clientY - r.top),
      );
    },
    { passive: false },
  );

  canvas.addEventListener("pointerdown", (event) => {
    canvas.setPointerCapture(event.pointerId);
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      pinch = { distance: Math.hypot(a.x - b.x, a.y - b.y) };
    }
  });

  canvas.addEventListener("pointermove", (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const now = { x: event.clientX, y: event.clientY };
    pointers.set(event.pointerId, now);
    if (pointers.size === 1) {
      control.setView(panBy(control.getView(), now.x - last.x, now.y - last.y));
    } else if (pointers.size === 2 && pinch) {
      const [a, b] = [...pointers.values()];
      const distance = Math.hypot(a.x - b.x, a.y - b.y);
      const r = canvas.getBoundingClientRect();
      const mx = (a.x + b.x) / 2 - r.left,
        my = (a.y + b.y) / 2 - r.top;
      let view = panBy(control.getView(), (now.x - last.x) / 2, (now.y - last.y) / 2);
      if (pinch.distance > 0) view = zoomAt(view, control.getViewport(), distance / pinch.distance, mx, my);
      pinch.distance = distance;
      control.setView(view);
    }
  });

  const end = (event: PointerEvent) => {
    pointers.delete(event.pointerId);
    if (pointers.size < 2) pinch = null;
  };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);
  canvas.addEventListener("dblclick", () => control.reset());
}
