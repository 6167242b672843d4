// Contours and whole results across a Worker boundary. A contour's state is already plain data
// (contourData.ts), so sending it is naming its buffers, and receiving it is checking it: no
// coefficient or length is computed again, and the receiver's output is the sender's, bit for bit.

import { checkContourData } from "../contour/checkContourData.ts";
import { contourOf, type Contour } from "../contour/contour.ts";
import { checkContour, contourBuffers, type ContourData } from "../contour/contourData.ts";
import { FORMAT_VERSION, type Generated } from "../build/generate.ts";
import { ORDERED_PAIRS, PARAM_SPECS, paramProblem, seedProblem, type ContourParams } from "../params/params.ts";
import { show } from "../params/show.ts";
import type { ContourPoint } from "../sampling/points.ts";

/** Data to post and the buffers to move with it: `postMessage(t.data, t.transfer)`. */
export interface Transfer<T> {
  /** Plain data: typed arrays, numbers, strings and plain objects (structuredClone keeps it). */
  readonly data: T;
  /** The ArrayBuffers behind data, each once. */
  readonly transfer: ArrayBuffer[];
}

/** A Generated result as plain data: what generatedTransfer gives and generatedFromData takes. */
export interface GeneratedData {
  readonly formatVersion: number;
  readonly params: ContourParams;
  readonly seed: string;
  /** Generated.edited: the via points were set by hand (absent: false). */
  readonly edited?: boolean;
  readonly contour: ContourData;
  /** 4 numbers a random point: x, y, t, s. */
  readonly randomPoints: Float64Array;
}

/**
 * A contour as plain data and the buffers to transfer with it. The data shares the contour's
 * arrays: once they are transferred, this contour is spent (every function refuses it, saying
 * so). To keep using it, post the data without the transfer list, which copies.
 *
 * @param contour - a contour from buildContour, generate or contourFromData
 * @returns { data, transfer } for postMessage(data, transfer) or structuredClone(data, { transfer })
 * @example
 * // in the worker
 * const { data, transfer } = contourTransfer(buildContour(viaPoints, 10));
 * postMessage(data, transfer);
 * // on the page
 * worker.onmessage = (event) => draw(contourFromData(event.data));
 */
export function contourTransfer(contour: Contour): Transfer<ContourData> {
  const data = checkContour(contour);
  return { data, transfer: contourBuffers(data) };
}

/**
 * The contour again from its data (contourTransfer's, after postMessage or structuredClone):
 * checked in one pass, nothing recomputed, every sample bit-identical to the sender's. The
 * contour takes the arrays over; do not change them afterwards.
 *
 * @param data - the data of contourTransfer
 * @returns the contour
 * @throws TypeError or RangeError naming the field that is missing, of the wrong kind or size,
 *   or not finite
 * @example
 * const copy = contourFromData(structuredClone(contourTransfer(contour).data));
 * copy.pointAtLength(5).x === contour.pointAtLength(5).x; // true, to the bit
 */
export function contourFromData(data: ContourData): Contour {
  return contourOf(checkContourData(data, "data"));
}

function checkGenerated(result: unknown): Generated {
  const r = result as Generated | null;
  if (r === null || typeof r !== "object" || !Array.isArray(r.randomPoints) || typeof r.seed !== "string") {
    throw new TypeError(`result must be the result of generate(params, seed), got ${show(result)}`);
  }
  return r;
}

/**
 * A whole Generated result as plain data, and the buffers to transfer with it (its contour's
 * and the random points'). Like contourTransfer, transferring spends the result's contour.
 *
 * @param result - the result of generate or generatedFromData
 * @returns { data, transfer } for postMessage
 * @example
 * const { data, transfer } = generatedTransfer(generate({ viaPointCount: 9 }, "misty-heron-42"));
 * postMessage(data, transfer);
 */
export function generatedTransfer(result: Generated): Transfer<GeneratedData> {
  const r = checkGenerated(result);
  const contour = checkContour(r.contour);
  const randomPoints = new Float64Array(4 * r.randomPoints.length);
  r.randomPoints.forEach((p: ContourPoint, k) => {
    const values = [p?.x, p?.y, p?.t, p?.s];
    if (!values.every((v) => typeof v === "number" && Number.isFinite(v))) {
      throw new TypeError(`result.randomPoints[${k}] must have finite numbers x, y, t and s, got ${show(p)}`);
    }
    randomPoints.set(values as number[], 4 * k);
  });
  const params = {} as ContourParams;
  for (const spec of PARAM_SPECS) params[spec.name] = r.params[spec.name];
  const edited = r.edited === true;
  const data = { formatVersion: r.formatVersion, params, seed: r.seed, edited, contour, randomPoints };
  return { data, transfer: [...contourBuffers(contour), randomPoints.buffer] };
}

function checkParams(value: unknown): ContourParams {
  if (value === null || typeof value !== "object") {
    throw new TypeError(`data.params must be an object of contour parameters, got ${show(value)}`);
  }
  const params = {} as ContourParams;
  for (const spec of PARAM_SPECS) {
    const v = (value as Record<string, unknown>)[spec.name];
    const problem = paramProblem(spec, v);
    if (problem !== null)
      throw typeof v === "number" ? new RangeError(`data.params.${problem}`) : new TypeError(`data.params.${problem}`);
    params[spec.name] = v as number;
  }
  for (const [lo, hi] of ORDERED_PAIRS) {
    if (params[lo] > params[hi]) {
      throw new RangeError(
        `data.params.${lo} must not exceed ${hi}, got ${lo} = ${params[lo]} and ${hi} = ${params[hi]}`,
      );
    }
  }
  return params;
}

/**
 * The Generated result again from generatedTransfer's data: checked, nothing recomputed, its
 * toJSON the sender's to the byte.
 *
 * @param data - the data of generatedTransfer
 * @returns the result, frozen as generate returns it
 * @throws TypeError or RangeError naming the field (e.g. "data.params.stepSize …",
 *   "data.contour.coef …", "data.randomPoints …")
 * @example
 * worker.onmessage = (event) => {
 *   const result = generatedFromData(event.data);
 *   download(toJSON(result));
 * };
 */
export function generatedFromData(data: GeneratedData): Generated {
  if (data === null || typeof data !== "object") {
    throw new TypeError(`data must be the data of generatedTransfer, got ${show(data)}`);
  }
  if (data.formatVersion !== FORMAT_VERSION) {
    throw new RangeError(`data.formatVersion must be ${FORMAT_VERSION}, got ${show(data.formatVersion)}`);
  }
  const seed = data.seed;
  const problem = seedProblem(seed);
  if (problem !== null)
    throw typeof seed === "string" ? new RangeError(`data.${problem}`) : new TypeError(`data.${problem}`);
  const params = Object.freeze(checkParams(data.params));
  const edited = data.edited ?? false;
  if (typeof edited !== "boolean")
    throw new TypeError(`data.edited must be true, false or absent, got ${show(edited)}`);
  const contourData = checkContourData(data.contour, "data.contour");
  if (params.viaPointCount !== contourData.count) {
    throw new RangeError(
      `data.params.viaPointCount must equal data.contour.count = ${contourData.count}, got ${params.viaPointCount}`,
    );
  }
  if (params.stepSize !== contourData.stepSize) {
    throw new RangeError(
      `data.params.stepSize must equal data.contour.stepSize = ${contourData.stepSize}, got ${params.stepSize}`,
    );
  }
  const packed = data.randomPoints;
  const expected = `a Float64Array of 4 × randPointCount = ${4 * params.randPointCount} numbers`;
  if (Object.prototype.toString.call(packed) !== "[object Float64Array]") {
    throw new TypeError(`data.randomPoints must be ${expected}, got ${show(packed)}`);
  }
  if (packed.length !== 4 * params.randPointCount) {
    throw new RangeError(`data.randomPoints must be ${expected}, got ${packed.length}`);
  }
  const randomPoints: ContourPoint[] = [];
  for (let k = 0; k < packed.length; k += 4) {
    for (let j = k; j < k + 4; j++) {
      if (!Number.isFinite(packed[j]))
        throw new RangeError(`data.randomPoints[${j}] must be a finite number, got ${packed[j]}`);
    }
    randomPoints.push(Object.freeze({ x: packed[k], y: packed[k + 1], t: packed[k + 2], s: packed[k + 3] }));
  }
  const contour = contourOf(contourData);
  return Object.freeze({
    formatVersion: FORMAT_VERSION,
    params,
    seed: seed as string,
    viaPoints: contour.viaPoints,
    edited,
    contour,
    randomPoints: Object.freeze(randomPoints),
  });
}
