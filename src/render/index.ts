// The renderer's public API: everything the app and the embeddable widget draw with. No GUI,
// no URL, no document beyond the canvas it is given.

export {
  fitView,
  zoomAt,
  panBy,
  deviceTransform,
  worldToScreen,
  screenToWorld,
  type View,
  type Viewport,
  type Insets,
} from "./view.ts";
export { prepareScene, indexAtTime, type Scene, type ScenePolyline } from "./scene.ts";
export { ContourPainter, TOLERANCE_PX, type Frame } from "./painter.ts";
export { PlotPainter, POSITION_SERIES, type PlotOptions, type PlotSeries, type SeriesSamples } from "./plots.ts";
export { ANALYSIS_SERIES, SPEED_SERIES, CURVATURE_SERIES, analysisTable } from "./analysisSeries.ts";
export {
  DEFAULT_DISPLAY,
  OPTION_LAYERS,
  layerOptions,
  type CachedLayer,
  type DisplayOptions,
  type DrawMode,
} from "./options.ts";
export { LIGHT, DARK, themeFor, type Theme } from "./theme.ts";
export { advanceTime, wrapTime, LAP_SECONDS, SPEED_RANGE, type Pacing } from "./pacing.ts";
export { Playback, MAX_FRAME_STEP } from "./playback.ts";
export { findLayerContexts, layerContexts, type Ctx2D, type LayerCanvas, type PainterLayers } from "./layer.ts";
export { compositePNG } from "./snapshot.ts";
export { drawHandles, handleScales, handleTips, niceScale, HANDLE_GRAB_PX, type EditOverlay } from "./handles.ts";
export { liveRanges, type LiveEdit } from "./liveEdit.ts";
export {
  colourRange,
  colourLegend,
  formatValue,
  COLOUR_BY_CHOICES,
  VIRIDIS_GRADIENT,
  type ColourBy,
  type ColourQuantity,
  type ColourRange,
  type ColourLegend,
} from "./colourBy.ts";
export { viridis, writeViridis, VIRIDIS_STOPS, BUCKET_COLOURS, COLOUR_BUCKETS } from "./colourMap.ts";
export { lapTimes, OffscreenFrames } from "./frameAt.ts";
