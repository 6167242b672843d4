// docs/format.md's retiming limits (Retiming, v1 extension): what each key may be and the one check
// every reader shares (the library, the share link, the CLI, the app). A refused value gets a
// sentence that names it and says what is allowed.

import { show } from "../params/show.ts";

/** The limits a retimed lap respects (docs/format.md's keys vmax, alat, along, adec, grip). */
export interface RetimeLimits {
  /** Top speed, world units per second (required: retiming applies when vmax is present). */
  vmax: number;
  /** Lateral acceleration limit: v²·|κ| ≤ alat. Absent: none. */
  alat?: number;
  /** Forward acceleration limit. Absent: none. */
  along?: number;
  /** Braking limit. Absent: along's value (and none when along is absent). */
  adec?: number;
  /** "box": each limit alone; "ellipse": the friction ellipse (needs alat and along). Default "box". */
  grip?: "box" | "ellipse";
}

/** The limits checked and completed: Infinity stands for "none". */
export interface CheckedLimits {
  readonly vmax: number;
  readonly alat: number;
  readonly along: number;
  readonly adec: number;
  readonly grip: "box" | "ellipse";
}

/** Each limit is a real number from 1e-9 to 1e9 (docs/format.md). */
export const RETIME_MIN = 1e-9;
export const RETIME_MAX = 1e9;
/** The numeric keys in docs/format.md's order. */
export const RETIME_NUMBER_KEYS = ["vmax", "alat", "along", "adec"] as const;
export type RetimeNumberKey = (typeof RETIME_NUMBER_KEYS)[number];

const RANGE = `a number from ${RETIME_MIN} to ${RETIME_MAX}`;
const MEANING: Record<RetimeNumberKey, string> = {
  vmax: "top speed",
  alat: "lateral acceleration limit",
  along: "forward acceleration limit",
  adec: "braking limit",
};

/** Why `value` is not a valid limit `key`, in one sentence; undefined when it is valid. */
export function retimeValueProblem(key: RetimeNumberKey, value: unknown): string | undefined {
  if (typeof value === "number" && value >= RETIME_MIN && value <= RETIME_MAX) return undefined;
  const got = typeof value === "number" ? String(value) : show(value);
  return `${key} (${MEANING[key]}) must be ${RANGE}, got ${got}`;
}

/** Why the grip is refused, or undefined. */
export function gripProblem(grip: unknown, alat: unknown, along: unknown): string | undefined {
  if (grip !== undefined && grip !== "box" && grip !== "ellipse") {
    return `grip must be "box" or "ellipse", got ${show(grip)}`;
  }
  if (grip === "ellipse" && (alat === undefined || along === undefined)) {
    const missing = [alat === undefined ? "alat" : "", along === undefined ? "along" : ""].filter((k) => k !== "");
    return `grip=ellipse needs both alat and along (the ellipse's axes); ${missing.join(" and ")} missing: give ${missing.length > 1 ? "them" : "it"} or use grip=box`;
  }
  return undefined;
}

/**
 * The limits, checked: vmax required, every other number optional, each from 1e-9 to 1e9;
 * adec defaults to along; "ellipse" needs alat and along.
 * @throws TypeError or RangeError with a sentence naming the value and what is allowed
 */
export function checkRetimeLimits(limits: unknown): CheckedLimits {
  if (limits === null || typeof limits !== "object") {
    throw new TypeError(`limits must be an object { vmax, alat?, along?, adec?, grip? }, got ${show(limits)}`);
  }
  const l = limits as Record<string, unknown>;
  if (l.vmax === undefined) throw new TypeError(`limits.vmax (top speed) is required: ${RANGE}`);
  for (const key of RETIME_NUMBER_KEYS) {
    if (key !== "vmax" && l[key] === undefined) continue;
    const problem = retimeValueProblem(key, l[key]);
    if (problem !== undefined) throw typeof l[key] === "number" ? new RangeError(problem) : new TypeError(problem);
  }
  const grip = gripProblem(l.grip, l.alat, l.along);
  if (grip !== undefined) throw new TypeError(grip);
  const along = (l.along as number | undefined) ?? Infinity;
  return Object.freeze({
    vmax: l.vmax as number,
    alat: (l.alat as number | undefined) ?? Infinity,
    along,
    adec: (l.adec as number | undefined) ?? along,
    grip: (l.grip as "box" | "ellipse" | undefined) ?? "box",
  });
}

/** The limits as given (no Infinity), for a JSON export or a link: the keys that are set. */
export function givenLimits(limits: CheckedLimits): RetimeLimits {
  const out: RetimeLimits = { vmax: limits.vmax };
  if (limits.alat < Infinity) out.alat = limits.alat;
  if (limits.along < Infinity) out.along = limits.along;
  if (limits.adec < Infinity && limits.adec !== limits.along) out.adec = limits.adec;
  if (limits.grip === "ellipse") out.grip = "ellipse";
  return out;
}
