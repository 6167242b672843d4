// docs/format.md's retiming keys in a share link (Retiming, v1 extension): `vmax`, `alat`, `along`,
// `adec`, `grip`. Written as the keys that differ from their defaults (adec only when it is not
// along's value, grip only when "ellipse"), each number the shortest decimal that reads back to
// the same double; read by the format's rules, never throwing: a bad value is ignored with a sentence
// that names it and says what is allowed (the checks are limits.ts's, shared with retime()).

import { isDecimal } from "../params/decimal.ts";
import {
  checkRetimeLimits,
  givenLimits,
  gripProblem,
  RETIME_NUMBER_KEYS,
  retimeValueProblem,
  type RetimeLimits,
  type RetimeNumberKey,
} from "../retime/limits.ts";

/** The share link's retiming keys, in docs/format.md's order. */
export const RETIME_KEYS = [...RETIME_NUMBER_KEYS, "grip"] as const;
export type RetimeKey = (typeof RETIME_KEYS)[number];

/** Whether `key` is one of the retiming keys. */
export function isRetimeKey(key: string): key is RetimeKey {
  return (RETIME_KEYS as readonly string[]).includes(key);
}

/**
 * The retiming keys of checked limits, as a query part without a leading "&" ("" for none).
 * @throws TypeError or RangeError naming the value and what is allowed (limits.ts's checks)
 */
export function writeRetimeQuery(limits: RetimeLimits | null | undefined): string {
  if (limits === null || limits === undefined) return "";
  const given = givenLimits(checkRetimeLimits(limits));
  const parts: string[] = [];
  for (const key of RETIME_NUMBER_KEYS) {
    const v = given[key];
    // String(v) of a number from 1e-9 to 1e9 is digits, ".", "e" and "-": nothing to escape.
    if (v !== undefined) parts.push(`${key}=${String(v)}`);
  }
  if (given.grip === "ellipse") parts.push("grip=ellipse");
  return parts.join("&");
}

/** One number key's text read, or the sentence why it is ignored. */
function readLimit(key: RetimeNumberKey, text: string): { value?: number; problem?: string } {
  const trimmed = text.trim();
  const what = key === "vmax" ? "the loop keeps its own timing" : `no ${key}`;
  const value = isDecimal(trimmed) ? Number(trimmed) : undefined;
  const problem = retimeValueProblem(key, value ?? trimmed);
  if (problem !== undefined) return { problem: `${problem}; ignored, ${what}` };
  return { value };
}

/**
 * The limits a link's retiming keys say, or null (no retiming): `texts` holds each key's first
 * value as it came. Never throws; each key corrected or ignored appends one sentence to
 * `problems`. Retiming applies when a valid vmax is present; other keys without it are ignored
 * with a sentence; a bad grip, or grip=ellipse without both alat and along, falls back to box.
 */
export function readRetimeQuery(texts: ReadonlyMap<string, string>, problems: string[]): RetimeLimits | null {
  if (![...texts.keys()].some(isRetimeKey)) return null;
  const values: Partial<Record<RetimeNumberKey, number>> = {};
  for (const key of RETIME_NUMBER_KEYS) {
    const text = texts.get(key);
    if (text === undefined) continue;
    const read = readLimit(key, text);
    if (read.problem !== undefined) problems.push(read.problem);
    else values[key] = read.value;
  }
  const gripText = texts.get("grip");
  if (values.vmax === undefined) {
    const others = RETIME_KEYS.filter((k) => k !== "vmax" && texts.has(k) && (k === "grip" || values[k] !== undefined));
    if (others.length > 0) {
      const list = others.join(", ");
      const why = texts.has("vmax") ? "vmax is not valid" : "vmax is absent";
      problems.push(`${list} ignored: retiming applies only with a top speed vmax, and ${why}`);
    }
    return null;
  }
  const limits: RetimeLimits = { vmax: values.vmax };
  if (values.alat !== undefined) limits.alat = values.alat;
  if (values.along !== undefined) limits.along = values.along;
  if (values.adec !== undefined) limits.adec = values.adec;
  if (gripText !== undefined) {
    const grip = gripText.trim();
    const problem = gripProblem(grip, limits.alat, limits.along);
    if (problem !== undefined) problems.push(`${problem}; using grip=box`);
    else if (grip === "ellipse") limits.grip = "ellipse";
  }
  return limits;
}
