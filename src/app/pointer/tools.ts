// Pointer input on the canvas, routed to "tools". A tool claims a pointer when it goes down and
// then gets that pointer's moves until it is released; tools are asked in order, so a tool that
// grabs something (a via-point handle) goes before the one that pans when nothing is grabbed.
// Touch: two quick taps in one place are a double click (browsers do not all send dblclick for
// a double tap on an element with touch-action: none); the browser's own, if it sends one, is
// then ignored so the tools are not asked twice.

export interface CanvasPoint {
  /** CSS pixels from the canvas's top left corner. */
  readonly x: number;
  readonly y: number;
}

export interface PointerTool {
  /** True: this tool takes the pointer, and its moves and release come here. */
  down?(event: PointerEvent, at: CanvasPoint): boolean;
  move?(event: PointerEvent, at: CanvasPoint): void;
  /** Released or cancelled. */
  up?(event: PointerEvent, at: CanvasPoint): void;
  /** True: handled (the next tools are not asked). */
  wheel?(event: WheelEvent, at: CanvasPoint): boolean;
  doubleClick?(event: MouseEvent, at: CanvasPoint): boolean;
}

/** A tap: down and up within TAP_MS, moving under TAP_SLOP px. Two within DOUBLE_TAP_MS and DOUBLE_TAP_SLOP px: a double tap. */
const TAP_MS = 300;
const TAP_SLOP = 10;
const DOUBLE_TAP_MS = 350;
const DOUBLE_TAP_SLOP = 30;
/** A dblclick this soon after a touch ended comes from that touch. */
const TOUCH_DBLCLICK_MS = 800;

interface Touch {
  readonly x: number;
  readonly y: number;
  readonly time: number;
}

/** Tells double taps from the touch pointers' downs and ups (client px, event time stamps). */
export class DoubleTap {
  private readonly down = new Map<number, Touch>();
  /** More than one finger touched since the screen was last clear: not a tap. */
  private multi = false;
  private lastTap: Touch | null = null;
  lastTouchEnd = -Infinity;

  pointerDown(id: number, at: Touch): void {
    if (this.down.size > 0) this.multi = true;
    this.down.set(id, at);
  }

  /** True: this release ends a double tap. `cancelled`: a pointercancel, never a tap. */
  pointerUp(id: number, at: Touch, cancelled = false): boolean {
    const start = this.down.get(id);
    this.down.delete(id);
    this.lastTouchEnd = at.time;
    const multi = this.multi;
    if (this.down.size === 0) this.multi = false;
    const tap =
      start !== undefined &&
      !cancelled &&
      !multi &&
      at.time - start.time < TAP_MS &&
      Math.hypot(at.x - start.x, at.y - start.y) < TAP_SLOP;
    if (!tap) {
      this.lastTap = null;
      return false;
    }
    const last = this.lastTap;
    if (
      last !== null &&
      at.time - last.time < DOUBLE_TAP_MS &&
      Math.hypot(at.x - last.x, at.y - last.y) < DOUBLE_TAP_SLOP
    ) {
      this.lastTap = null;
      return true;
    }
    this.lastTap = at;
    return false;
  }
}

/** Listens on `canvas` for the tools (first one first); returns the function that stops listening. */
export function bindPointer(canvas: HTMLElement, tools: readonly PointerTool[]): () => void {
  const owners = new Map<number, PointerTool>();
  const at = (event: MouseEvent): CanvasPoint => {
    const r = canvas.getBoundingClientRect();
    return { x: event.clientX - r.left, y: event.clientY - r.top };
  };

  const onWheel = (event: WheelEvent) => {
    const point = at(event);
    if (tools.some((tool) => tool.wheel?.(event, point))) event.preventDefault();
  };
  const taps = new DoubleTap();
  const touch = (event: PointerEvent): Touch => ({ x: event.clientX, y: event.clientY, time: event.timeStamp });
  const onDown = (event: PointerEvent) => {
    if (event.pointerType === "touch") taps.pointerDown(event.pointerId, touch(event));
    const point = at(event);
    const owner = tools.find((tool) => tool.down?.(event, point));
    if (owner === undefined) return;
    owners.set(event.pointerId, owner);
    canvas.setPointerCapture(event.pointerId);
  };
  const onMove = (event: PointerEvent) => owners.get(event.pointerId)?.move?.(event, at(event));
  const onUp = (event: PointerEvent) => {
    const owner = owners.get(event.pointerId);
    owners.delete(event.pointerId);
    const point = at(event);
    owner?.up?.(event, point);
    if (event.pointerType === "touch" && taps.pointerUp(event.pointerId, touch(event), event.type === "pointercancel"))
      tools.some((tool) => tool.doubleClick?.(event, point));
  };
  const onDoubleClick = (event: MouseEvent) => {
    const fromTouch =
      (event as PointerEvent).pointerType === "touch" || event.timeStamp - taps.lastTouchEnd < TOUCH_DBLCLICK_MS;
    if (fromTouch) return;
    const point = at(event);
    tools.some((tool) => tool.doubleClick?.(event, point));
  };

  const listeners: [string, EventListener, AddEventListenerOptions?][] = [
    ["wheel", onWheel as EventListener, { passive: false }],
    ["pointerdown", onDown as EventListener],
    ["pointermove", onMove as EventListener],
    ["pointerup", onUp as EventListener],
    ["pointercancel", onUp as EventListener],
    ["dblclick", onDoubleClick as EventListener],
  ];
  for (const [type, listener, options] of listeners) canvas.addEventListener(type, listener, options);
  return () => {
    for (const [type, listener] of listeners) canvas.removeEventListener(type, listener);
    owners.clear();
  };
}
