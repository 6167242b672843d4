// The public API of the core, and only that: every name here is part of the package's semver
// surface (tests/publicApi.test.ts lists them, so that a change to it is deliberate). Pure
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
} from "./params.ts";
export { randomSeedWord, type Random } from "./random.ts";

// The generator: via points, coefficients, contours.
export { generate, FORMAT_VERSION, type Generated } from "./generate.ts";
export { withViaPoints, replaceViaPoints, type ViaPointChange, type RebuildOptions } from "./edit.ts";
export { drawViaPoints } from "./viaPoints.ts";
export { interpolateViaPoints, subdivideViaPoints } from "./morph.ts";
export { quinticCoefficients, type Sextuple } from "./quintic.ts";
export { buildContour, type Contour, type ViaPoint, type Vec2, type Box, type SegmentCoefficients } from "./contour.ts";

// Across a Worker boundary.
export {
  contourTransfer,
  contourFromData,
  generatedTransfer,
  generatedFromData,
  type Transfer,
  type GeneratedData,
} from "./transfer.ts";
export type { ContourData } from "./contourData.ts";

// Points on a contour, and the contour as a polyline.
export {
  randomPoints,
  naiveRandomPoints,
  evenlySpacedPoints,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  type ContourPoint,
} from "./sampling.ts";
export { flattenContour, type Polyline } from "./flatten.ts";

// For controllers, plotters and data work: the trajectory table and the contour's figures.
export {
  sampleTrajectory,
  TRAJECTORY_COLUMNS,
  type Trajectory,
  type TrajectoryColumn,
  type TrajectoryOptions,
} from "./trajectory.ts";
export { contourStats, type ContourStats, type Extreme } from "./stats.ts";

// Share links, exports and embedding.
export { toQuery, parseQuery, correctParam, SEED_KEY, FORMAT_KEY, type ParsedQuery } from "./query.ts";
export { VIA_KEY } from "./viaQuery.ts";
export { toJSON } from "./export/json.ts";
export { fromJSON, type ParsedJSON } from "./fromJSON.ts";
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
export { embedSnippets, type EmbedSnippets } from "./embed.ts";
