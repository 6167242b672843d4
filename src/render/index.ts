// The renderer's public API: everything the app and the embeddable widget draw with. No GUI,
// no URL, no document beyond the canvas it is given.

export {
  fitView,
  zoomAt,
  panBy,
  deviceTransform,
  sameView,
  NO_INSETS,
  type View,
  type Viewport,
  type Insets,
} from "./view.ts";
export { prepareScene, indexAtTime, type Scene, type ScenePolyline } from "./scene.ts";
export { ContourPainter, TOLERANCE_PX, type Frame, type PainterLayers } from "./painter.ts";
export { PlotPainter, type PlotOptions } from "./plots.ts";
export { DEFAULT_DISPLAY, MAX_NUMBERED_VIA_POINTS, type DisplayOptions, type DrawMode } from "./options.ts";
export { LIGHT, DARK, themeFor, type Theme } from "./theme.ts";
export { advanceTime, wrapTime, LAP_SECONDS, SPEED_RANGE, type Pacing } from "./pacing.ts";
export type { Ctx2D } from "./layer.ts";
