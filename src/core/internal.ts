// What the app, the widget, the renderer, the benchmarks and the tests share with the core
// beyond its public API: helpers with no promise of stability, kept out of index.ts so that the
// package's surface is only what it means to offer. Every export is @internal: the package's
// declarations (vite.lib.config.ts, stripInternal) leave them out.

import type { Contour } from "./contour/contour.ts";
import { checkContour } from "./contour/contourData.ts";
import { viaPointAtTime } from "./build/morph.ts";
import type { Segments, ViaPoint } from "./spline/segments.ts";

/** @internal */
export { wrapModulo } from "./math/wrap.ts";
/** How a message shows a value it refuses (the formats' checks share it). @internal */
export { show } from "./params/show.ts";
/** The generator of format v1 (seedrandom's ARC4) for any string: the gallery's seed lists. @internal */
export { arc4 } from "./params/arc4.ts";
/** @internal */
export { isDecimalNumber, linkQuery, orderPairs, paramsQuery, truncateSeed } from "./codec/query.ts";
/** @internal */
export { escapeAttribute } from "./codec/embed.ts";
/** The known name nearest to a mistyped one (the CLI's "did you mean"). @internal */
export { nearestName } from "./params/names.ts";
/** @internal */
export { emitSegment } from "./sampling/flatten.ts";
/** @internal */
export { readViaInto, writeVia } from "./codec/viaQuery.ts";
/** @internal */
export { VIA_FIELDS, clampViaPoint, type ViaField } from "./build/handViaPoints.ts";
/** @internal */
export { drawViaPoint } from "./build/drawViaPoints.ts";
/** @internal */
export { describeNumberRule, nearestInRule, readNumberField, type NumberRule } from "./params/numberRule.ts";
/** The recorder's comment in a video or GIF. @internal */
export { mediaComment } from "./export/metadata.ts";
/** @internal */
export { withGIFComment } from "./codec/gifComment.ts";
/** @internal */
export { readPlotTime } from "./codec/fileMeta.ts";

/** The contour's normalised polynomials (count, stepSize, coef), read-only by convention. @internal */
export function contourSegments(contour: Contour): Segments {
  return checkContour(contour);
}

/** Pieces in the contour's arc-length table: a measure of its size and build cost. @internal */
export function arcLengthPieceCount(contour: Contour): number {
  return checkContour(contour).arcLength.pieceLength.length;
}

/** @internal */
export {
  planMorph,
  morphSeedAt,
  smootherstep,
  bestCyclicShift,
  rotateViaPoints,
  commonCount,
  type MorphPlan,
} from "./build/morph.ts";

/** The via point where the curve is at time t, with its own velocity and acceleration (unclamped). @internal */
export function curveViaPoint(contour: Contour, t: number): ViaPoint {
  return viaPointAtTime(checkContour(contour), t);
}
// The retiming limits' one check and its sentences (the app's Drive folder reads its fields with them).
export {
  checkRetimeLimits,
  givenLimits,
  gripProblem,
  retimeValueProblem,
  RETIME_NUMBER_KEYS,
  type RetimeNumberKey,
} from "./retime/limits.ts";
// A track's link keys and their checks (the format's track, gap, kmax): the app's Track folder, the widget's
// attributes and the gallery read them with these.
export {
  TRACK_KEYS,
  TRACK_RULES,
  correctTrackOption,
  isTrackKey,
  readTrackQuery,
  trackFitProblem,
  trackKeys,
  trackRange,
  trackValueProblem,
  writeTrackQuery,
  type TrackKey,
  type TrackKeys,
  type TrackOption,
} from "./codec/trackQuery.ts";
// A link's retiming keys read by the link's rules (the widget's vmax … grip attributes read them so).
export { RETIME_KEYS, readRetimeQuery } from "./codec/retimeQuery.ts";
