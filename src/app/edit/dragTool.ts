// The edit mode's pointer tool: grab a via point, or the selected one's velocity or
// acceleration handle, and drag it; double-click the curve to insert a via point there. Shift
// keeps a drag horizontal or vertical; values snap to whole numbers (the seed's via points are
// integers), or to 0.001 with Alt, and only the components the drag moves are snapped. The view
// holds still for the whole drag (host.holdView) and the pointer's travel is read in that view,
// so the grabbed mark stays under the cursor. A press that grabs nothing goes on to the pan/zoom tool.

import type { ViaPoint } from "../../core/index.ts";
import {
  HANDLE_GRAB_PX,
  TOLERANCE_PX,
  handleTips,
  screenToWorld,
  worldToScreen,
  type View,
  type Viewport,
} from "../../render/index.ts";
import type { CanvasPoint, PointerTool } from "../pointer/tools.ts";
import type { EditMode } from "./editMode.ts";

type GrabKind = "point" | "velocity" | "acceleration";

interface Grab {
  readonly kind: GrabKind;
  readonly index: number;
  readonly start: Readonly<ViaPoint>;
  /** Where the press was, in CSS px, and the view it was made in (held until the release). */
  readonly from: CanvasPoint;
  readonly scale: number;
  readonly pointerId: number;
  last: ViaPoint | null;
}

export interface DragHost {
  readonly edit: EditMode;
  view(): View;
  viewport(): Viewport;
  viaPoints(): readonly Readonly<ViaPoint>[];
  /** The curve on screen as a polyline (world x, y pairs and each point's t). */
  polyline(): { readonly xy: Float64Array; readonly t: Float64Array; readonly count: number };
  /** Holds the view still (true) for a drag, or lets it follow the loop again (false). */
  holdView(hold: boolean): void;
}

function snap(value: number, fine: boolean): number {
  // Rounding in thousandths from the integer part avoids 0.1 + 0.2-style tails.
  return fine ? Math.round(value * 1000) / 1000 : Math.round(value);
}

export class DragTool implements PointerTool {
  private grab: Grab | null = null;

  constructor(private readonly host: DragHost) {}

  down(event: PointerEvent, at: CanvasPoint): boolean {
    const { edit } = this.host;
    if (!edit.active || this.grab !== null || event.button > 0) return false;
    const hit = this.hitTest(at);
    if (hit === null) return false;
    this.host.holdView(true); // before the selection: a new selection must not refit the view either
    edit.select(hit.index);
    edit.beginDrag(hit.index);
    this.grab = {
      ...hit,
      start: this.host.viaPoints()[hit.index],
      from: { x: at.x, y: at.y },
      scale: this.host.view().scale,
      pointerId: event.pointerId,
      last: null,
    };
    return true;
  }

  move(event: PointerEvent, at: CanvasPoint): void {
    const grab = this.grab;
    if (grab === null || event.pointerId !== grab.pointerId) return;
    // World units of the travel in the held view (screen y points down, world y up).
    let dx = (at.x - grab.from.x) / grab.scale,
      dy = (grab.from.y - at.y) / grab.scale;
    if (event.shiftKey) {
      if (Math.abs(dx) >= Math.abs(dy)) dy = 0;
      else dx = 0;
    }
    const point = this.moved(grab, dx, dy, event.altKey);
    grab.last = point;
    this.host.edit.setPoint(grab.index, point, false);
  }

  up(event: PointerEvent): void {
    const grab = this.grab;
    if (grab === null || event.pointerId !== grab.pointerId) return;
    this.grab = null;
    this.host.edit.endDrag();
    // One history entry for the whole drag; a click that did not move changes nothing.
    if (grab.last !== null) this.host.edit.setPoint(grab.index, grab.last, true);
    this.host.holdView(false);
  }

  doubleClick(_event: MouseEvent, at: CanvasPoint): boolean {
    if (!this.host.edit.active) return false;
    const t = this.curveTimeNear(at);
    if (t === null) return false;
    this.host.edit.insertAt(t);
    return true;
  }

  private moved(grab: Grab, dx: number, dy: number, fine: boolean): ViaPoint {
    const p = { ...grab.start };
    const overlay = this.host.edit.overlay();
    // A component the drag does not move keeps its value exactly (a fraction is not snapped away).
    const step = (value: number, by: number) => (by === 0 ? value : snap(value + by, fine));
    if (grab.kind === "point" || overlay === null) {
      p.x = step(p.x, dx);
      p.y = step(p.y, dy);
    } else if (grab.kind === "velocity") {
      p.vx = step(p.vx, dx / overlay.velocityScale);
      p.vy = step(p.vy, dy / overlay.velocityScale);
    } else {
      p.ax = step(p.ax, dx / overlay.accelerationScale);
      p.ay = step(p.ay, dy / overlay.accelerationScale);
    }
    return p;
  }

  /** The selected point's handle tips first (they sit on top), then the nearest via point. */
  private hitTest(at: CanvasPoint): { kind: GrabKind; index: number } | null {
    const view = this.host.view(),
      viewport = this.host.viewport();
    const via = this.host.viaPoints();
    const near = (x: number, y: number) => {
      const s = worldToScreen(view, viewport, x, y);
      return Math.hypot(s.x - at.x, s.y - at.y);
    };
    const selected = this.host.edit.selected;
    const overlay = this.host.edit.overlay();
    if (selected !== null && selected < via.length && overlay !== null) {
      const tips = handleTips(via[selected], overlay);
      const dv = near(tips.velocity.x, tips.velocity.y),
        da = near(tips.acceleration.x, tips.acceleration.y);
      if (Math.min(dv, da) <= HANDLE_GRAB_PX) return { kind: dv <= da ? "velocity" : "acceleration", index: selected };
    }
    let best = -1,
      bestDistance = HANDLE_GRAB_PX;
    for (let i = 0; i < via.length; i++) {
      const d = near(via[i].x, via[i].y);
      if (d <= bestDistance) {
        best = i;
        bestDistance = d;
      }
    }
    return best < 0 ? null : { kind: "point", index: best };
  }

  /** t of the curve's point nearest to `at` (on the polyline's edges), within grabbing distance. */
  private curveTimeNear(at: CanvasPoint): number | null {
    const view = this.host.view(),
      viewport = this.host.viewport();
    const { xy, t, count } = this.host.polyline();
    const w = screenToWorld(view, viewport, at.x, at.y);
    const reach = (HANDLE_GRAB_PX + TOLERANCE_PX) / view.scale;
    let best: number | null = null,
      bestSquared = reach * reach;
    for (let k = 0; k + 1 < count; k++) {
      const ax = xy[2 * k],
        ay = xy[2 * k + 1];
      const ex = xy[2 * k + 2] - ax,
        ey = xy[2 * k + 3] - ay;
      const length2 = ex * ex + ey * ey;
      const u = length2 > 0 ? Math.min(1, Math.max(0, ((w.x - ax) * ex + (w.y - ay) * ey) / length2)) : 0;
      const dx = ax + u * ex - w.x,
        dy = ay + u * ey - w.y;
      const d = dx * dx + dy * dy;
      if (d <= bestSquared) {
        // Within a flattened edge t is near enough linear: the edge is within TOLERANCE_PX of the curve.
        best = t[k] + u * (t[k + 1] - t[k]);
        bestSquared = d;
      }
    }
    return best;
  }
}
