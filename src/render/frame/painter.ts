// The painter of the app, the gallery's pages and the recorder: loopPainter.ts's LoopPainter with
// every painter step (colour-by, a track's edges and start line, edit mode's handles and drag).
// The widget draws with a LoopPainter and adds each step with its feature's code (issue 21).

import { COLOUR_STEPS } from "./colourRuns.ts";
import type { Ctx2D, PainterLayers } from "./layer.ts";
import { EDIT_STEPS } from "./liveEdit.ts";
import { LoopPainter } from "./loopPainter.ts";
import { TRACK_STEPS } from "./trackPaint.ts";

export type { PainterLayers } from "./layer.ts";
export { CURVE_POINTS_PER_FRAME, TOLERANCE_PX, type Frame, type PainterSteps } from "./loopPainter.ts";

export class ContourPainter extends LoopPainter {
  constructor(target: Ctx2D | PainterLayers) {
    super(target, { colour: COLOUR_STEPS, track: TRACK_STEPS, edit: EDIT_STEPS });
  }
}
