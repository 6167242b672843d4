// The public API of the core, and only that: every name here is part of the package's semver
// surface (tests/core/publicApi.test.ts lists them, so that a change to it is deliberate). Pure
// functions over plain data, for the app, the widget and anyone who imports the package.
// Helpers that the app shares with the core are in internal.ts, with no such promise.

// Parameters, their ranges and the seed.
export {
  DEFAULT_PARAMS,
  LIMITS,
  PARAM_SPECS,
  PARAM_SPEC,
  ORDERED_PAIRS,
  describeRange,
  resolveParams,
  seedProblem,
  checkSeed,
  type ContourParams,
  type ParamName,
  type ParamSpec,
} from "./params/params.ts";
export { randomSeedWord, type Random } from "./params/random.ts";

// The generator: via points, coefficients, contours.
export { generate, FORMAT_VERSION, type Generated } from "./build/generate.ts";
export { withViaPoints, replaceViaPoints, type ViaPointChange, type RebuildOptions } from "./build/edit.ts";
export { drawViaPoints } from "./build/drawViaPoints.ts";
export { interpolateViaPoints, subdivideViaPoints } from "./build/morph.ts";
export { quinticCoefficients, type Sextuple } from "./spline/quintic.ts";
export {
  buildContour,
  type Contour,
  type ViaPoint,
  type Vec2,
  type Box,
  type SegmentCoefficients,
} from "./contour/contour.ts";

// Across a Worker boundary.
export {
  contourTransfer,
  contourFromData,
  generatedTransfer,
  generatedFromData,
  type Transfer,
  type GeneratedData,
} from "./codec/transfer.ts";
export type { ContourData } from "./contour/contourData.ts";

// Points on a contour, and the contour as a polyline.
export {
  randomPoints,
  naiveRandomPoints,
  evenlySpacedPoints,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  type ContourPoint,
} from "./sampling/points.ts";
export { flattenContour, type Polyline } from "./sampling/flatten.ts";

// For controllers, plotters and data work: the trajectory table and the contour's figures.
export {
  sampleTrajectory,
  TRAJECTORY_COLUMNS,
  type Trajectory,
  type TrajectoryColumn,
  type TrajectoryOptions,
} from "./sampling/trajectory.ts";
export { contourStats, type ContourStats, type Extreme } from "./analysis/stats.ts";

// Share links, exports and embedding.
export { toQuery, parseQuery, correctParam, SEED_KEY, FORMAT_KEY, type ParsedQuery } from "./codec/query.ts";
export { VIA_KEY } from "./codec/viaQuery.ts";
export { toJSON, type FileOptions } from "./export/json.ts";
export { fromJSON, type ParsedJSON } from "./codec/fromJSON.ts";
export { toSVG, type SVGOptions } from "./export/svg.ts";
export type { PaperSize } from "./export/plotterSvg.ts";
export {
  toTrajectoryCSV,
  toTrajectoryJSON,
  trajectoryCSVChunks,
  trajectoryJSONChunks,
} from "./export/trajectoryTable.ts";
export { toCoefficientCSV } from "./export/coefficientTable.ts";
export { toCSV } from "./export/csv.ts";
export { embedSnippets, type EmbedSnippets } from "./codec/embed.ts";

// Files that lead back to their loop: the link and JSON an SVG, PNG, video or table carries.
export { fromFile, type ParsedFile } from "./codec/fromFile.ts";
export { fileMetadata, withPNGMetadata, linkComment, PNG_JSON_LIMIT, type FileMetadata } from "./export/metadata.ts";
export { plotTime, AXIDRAW_DEFAULTS, type PlotTime, type PlotSpeeds } from "./export/plotTime.ts";
export { toPlotSheet, type PlotSheetOptions } from "./export/plotSheet.ts";

// Retiming: the loop driven as fast as given limits allow (docs/format.md's Retiming).
export { retime, type SpeedProfile, type Phase } from "./retime/profile.ts";
export type { RetimeLimits } from "./retime/limits.ts";
export type { PhaseKind } from "./retime/spans.ts";
export {
  sampleRetimed,
  RETIMED_COLUMNS,
  type RetimedTable,
  type RetimedOptions,
  type RetimedColumn,
} from "./retime/retimedTable.ts";
export { toRetimedCSV, toRetimedJSON, retimedCSVChunks } from "./export/retimedTable.ts";
export {
  generateTrack,
  trackStart,
  STRAIGHT_FRACTION,
  type GeneratedTrack,
  type TrackInfo,
  type TrackStart,
} from "./track/generateTrack.ts";
export { trackStats, type TrackStats, type TrackCondition } from "./track/trackStats.ts";
export { handTrack, type TrackLoop } from "./track/handTrack.ts";
export { checkTrackOptions, MAX_ATTEMPTS, TRACK_MARGIN, TRACK_VIA_POINTS, type TrackOptions } from "./track/keys.ts";
export { trackEdges, type TrackEdges } from "./track/edges.ts";
// The files track tools read (docs/tracks.md, "Files").
export { toTumCSV, type TumCSVOptions } from "./trackFiles/tumCsv.ts";
export { toRosMap, MAX_MAP_PIXELS, type RosMapOptions, type RosMap } from "./trackFiles/rosMap.ts";
export { toTrackSVG, type TrackSVGOptions } from "./trackFiles/trackSvg.ts";
export { toTrackJSON } from "./trackFiles/trackJson.ts";
