// docs/format.md's `via` key: every via point of an edited contour in a share link,
// `x,y,vx,vy,ax,ay;x,y,…`. Written with the shortest decimal that reads back to the same double,
// so that a link round-trips exactly; read by docs/format.md's rules, never throwing.

import { isDecimal } from "../params/decimal.ts";
import { VIA_FIELDS } from "../build/handViaPoints.ts";
import { LIMITS, type ContourParams } from "../params/params.ts";
import { show } from "../params/show.ts";
import { VIA_STRIDE, viaPointAt, type ViaPoint } from "../spline/segments.ts";

/** The share link's key of the via points set by hand. */
export const VIA_KEY = "via";

/** String(v), except that −0 is "-0" (String gives "0"): docs/format.md says a link round-trips exactly. */
function viaNumber(v: number): string {
  return Object.is(v, -0) ? "-0" : String(v);
}

/** The `via` value of checked via points: `,` inside a tuple, `;` between tuples, unescaped. */
export function writeVia(points: readonly ViaPoint[]): string {
  const tuples: string[] = [];
  for (const p of points) {
    tuples.push(
      `${viaNumber(p.x)},${viaNumber(p.y)},${viaNumber(p.vx)},${viaNumber(p.vy)},${viaNumber(p.ax)},${viaNumber(p.ay)}`,
    );
  }
  return tuples.join(";");
}

export interface ViaReading {
  /** The via points, or null when the key is ignored (the contour is then the seed's draw). */
  viaPoints: ViaPoint[] | null;
  /** At most one sentence: why the key was ignored, or which values were clamped. */
  problems: string[];
}

const IGNORED = "ignoring via (using the seed's via points)";

function ignored(problem: string): ViaReading {
  return { viaPoints: null, problems: [`${problem}; ${IGNORED}`] };
}

/** Tuples in `text` (one more than its `;`), counted without splitting a possibly huge string. */
function tupleCount(text: string): number {
  let count = 1;
  for (let k = text.indexOf(";"); k !== -1; k = text.indexOf(";", k + 1)) count++;
  return count;
}

/**
 * A `via` value read by docs/format.md's rules: a tuple with the wrong count or a non-number ignores
 * the whole key, naming the first bad tuple (from 0); more than 1 000 tuples ignore it too; a
 * value beyond ±1e6 is clamped. Never throws.
 */
export function readVia(text: string): ViaReading {
  if (text === "") return ignored("via is empty");
  const max = LIMITS.maxLinkViaPoints;
  const count = tupleCount(text);
  if (count > max) return ignored(`via holds ${count} tuples, more than the ${max} a link may carry`);
  const tuples = text.split(";");
  const values = new Float64Array(6 * count);
  for (let i = 0; i < count; i++) {
    const tuple = tuples[i];
    if (tuple === "") return ignored(`via tuple ${i} is empty`);
    const fields = tuple.split(",");
    if (fields.length !== 6) {
      return ignored(`via tuple ${i} (${show(tuple)}) has ${fields.length} values, not 6`);
    }
    for (let k = 0; k < 6; k++) {
      if (fields[k] === "") return ignored(`via tuple ${i} has an empty value`);
      if (!isDecimal(fields[k])) {
        return ignored(`via tuple ${i} holds ${show(fields[k])}, which is not a number`);
      }
      values[6 * i + k] = Number(fields[k]);
    }
  }
  const problems: string[] = [];
  const limit = LIMITS.maxViaValue;
  let clamped = 0;
  for (let k = 0; k < values.length; k++) {
    const v = values[k];
    if (v >= -limit && v <= limit) continue;
    const used = v > 0 ? limit : -limit;
    values[k] = used;
    if (clamped++ === 0) {
      const i = Math.floor(k / 6);
      const where = `via tuple ${i} ${VIA_FIELDS[k - 6 * i]}=${show(tuples[i].split(",")[k - 6 * i])}`;
      problems.push(`${where} is out of range; using ${used} (allowed: ${-limit} to ${limit})`);
    }
  }
  if (clamped > 1) problems[0] += ` (and ${clamped - 1} more values out of range, clamped alike)`;
  const viaPoints: ViaPoint[] = [];
  for (let o = 0; o < values.length; o += VIA_STRIDE) viaPoints.push(viaPointAt(values, o));
  return { viaPoints, problems };
}

/**
 * A `via` value applied to the parameters, as a share link and the widget's attribute read it:
 * the via points, n set to their count (with a sentence when an `n` given disagrees), or null
 * (the key ignored, n as it was). Problems are appended to `problems`.
 */
export function readViaInto(
  text: string,
  params: ContourParams,
  givenCount: number | null,
  problems: string[],
): ViaPoint[] | null {
  const via = readVia(text);
  problems.push(...via.problems);
  const points = via.viaPoints;
  if (points === null) return null;
  if (givenCount !== null && givenCount !== points.length) {
    problems.push(`n=${givenCount} disagrees with the ${points.length} tuples of via; using ${points.length}`);
  }
  params.viaPointCount = points.length;
  return points;
}
