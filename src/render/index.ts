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
} from "./scene/view.ts";
export { prepareScene, indexAtTime, type Scene, type ScenePolyline } from "./scene/scene.ts";
export { prepareTrack, type SceneTrack } from "./scene/trackScene.ts";
export { drawTrackEdges, drawStartLine } from "./frame/trackPaint.ts";
export { trackColours, type TrackColours } from "./colour/trackColours.ts";
export { ContourPainter, TOLERANCE_PX, type Frame } from "./frame/painter.ts";
export { LoopPainter, type PainterSteps } from "./frame/loopPainter.ts";
export { COLOUR_STEPS } from "./frame/colourRuns.ts";
export { TRACK_STEPS } from "./frame/trackPaint.ts";
export { PlotPainter, POSITION_SERIES, type PlotOptions, type PlotSeries, type SeriesSamples } from "./plots/plots.ts";
export {
  SpeedProfilePainter,
  speedProfileSamples,
  PHASE_COLOURS,
  PHASE_NAMES,
  type ProfileSamples,
} from "./plots/speedProfile.ts";
export { ANALYSIS_SERIES, SPEED_SERIES, CURVATURE_SERIES, analysisTable } from "./plots/analysisSeries.ts";
export {
  DEFAULT_DISPLAY,
  OPTION_LAYERS,
  layerOptions,
  type CachedLayer,
  type DisplayOptions,
  type DrawMode,
} from "./scene/options.ts";
export { LIGHT, DARK, themeFor, type Theme } from "./colour/theme.ts";
export { advanceTime, wrapTime, LAP_SECONDS, SPEED_RANGE, type Pacing } from "./time/pacing.ts";
export { Playback, MAX_FRAME_STEP } from "./time/playback.ts";
export { findLayerContexts, layerContexts, type Ctx2D, type LayerCanvas, type PainterLayers } from "./frame/layer.ts";
export { compositePNG } from "./file/png.ts";
export {
  drawHandles,
  handleScales,
  handleTips,
  niceScale,
  HANDLE_GRAB_PX,
  type EditOverlay,
  type LiveEdit,
} from "./frame/handles.ts";
export { liveRanges } from "./frame/liveEdit.ts";
export {
  colourRange,
  colourLegend,
  formatValue,
  setRetimedProfile,
  retimedProfileOf,
  COLOUR_BY_CHOICES,
  VIRIDIS_GRADIENT,
  type ColourBy,
  type ColourQuantity,
  type ColourRange,
  type ColourLegend,
} from "./colour/colourBy.ts";
export { viridis, writeViridis, VIRIDIS_STOPS, BUCKET_COLOURS, COLOUR_BUCKETS } from "./colour/colourMap.ts";
export { lapTimes, OffscreenFrames } from "./time/frameAt.ts";
export { describeLoop } from "./scene/describeLoop.ts";
