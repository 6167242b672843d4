// The public API of the core: pure functions over plain data, for the app, the widget and
// anyone who imports the package. Everything else in src/core is internal.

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
export { quinticCoefficients, type Sextuple } from "./quintic.ts";
export { drawViaPoints } from "./viaPoints.ts";
export { buildContour, type Contour, type ViaPoint, type Vec2, type Box, type SegmentCoefficients } from "./contour.ts";
export { generate, FORMAT_VERSION, type Generated } from "./generate.ts";
export {
  randomPoints,
  naiveRandomPoints,
  evenlySpacedPoints,
  samplePointsAtFractions,
  samplePointsAtTimeFractions,
  type ContourPoint,
} from "./sampling.ts";
export { flattenContour, type Polyline } from "./flatten.ts";
export { toQuery, parseQuery, correctParam, SEED_KEY, FORMAT_KEY, type ParsedQuery } from "./query.ts";
export { randomSeedWord, type Random } from "./random.ts";
export { toJSON } from "./export/json.ts";
export { toSVG, type SVGOptions } from "./export/svg.ts";
export { toCSV } from "./export/csv.ts";
export { embedSnippets, escapeAttribute, type EmbedSnippets } from "./embed.ts";
export { wrapModulo } from "./wrap.ts";
export { isDecimalNumber, orderPairs, truncateSeed } from "./query.ts";
