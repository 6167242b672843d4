// Pointer input on the canvas, routed to "tools". A tool claims a pointer when it goes down and
// then gets that pointer's moves until it is released; tools are asked in order, so a tool that
// grabs something (a via-point handle) goes before the one that pans when nothing is grabbed.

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
  const onDown = (event: PointerEvent) => {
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
    owner?.up?.(event, at(event));
  };
  const onDoubleClick = (event: MouseEvent) => {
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
