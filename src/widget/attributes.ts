// From the element's attributes to a valid configuration, never an exception. The contour's
// attributes are docs/format.md's URL keys and follow the share link's rules (core's correctParam), so
// `<quintic-loop n="7">` and `?n=7` mean the same loop; the display attributes are the widget's
// own. Every value that had to change yields one sentence naming the attribute and the value used.
// `via` (docs/format.md's edited contours) is read exactly as a link's `via` key, and so are a
// track's `track`, `gap`, `kmax` and the retiming keys `vmax`, `alat`, `along`, `adec`, `grip`.

import {
  PARAM_SPECS,
  VIA_KEY,
  correctParam,
  seedProblem,
  toQuery,
  type ContourParams,
  type ParamSpec,
  type RetimeLimits,
  type ViaPoint,
} from "../core/index.ts";
import {
  RETIME_KEYS,
  TRACK_KEYS,
  orderPairs,
  readRetimeQuery,
  readTrackQuery,
  readViaInto,
  truncateSeed,
  type TrackKeys,
} from "../core/internal.ts";
import type { ColourBy, DrawMode, Pacing } from "../render/index.ts";
// pacing.ts, not the index: reading attributes needs one constant, not the painters.
import { SPEED_RANGE } from "../render/time/pacing.ts";

/** The widget's colours: "auto" (the page's prefers-color-scheme), "light" or "dark". */
export type ThemeChoice = "auto" | "light" | "dark";

export interface WidgetDisplay {
  autoplay: boolean;
  /** Laps per 12 s, as the app's speed. */
  speed: number;
  pacing: Pacing;
  /** The small play / new seed / speed panel. */
  controls: boolean;
  theme: ThemeChoice;
  mode: DrawMode;
  /** Colour the loop by speed or by curvature, with a small legend. */
  colourBy: ColourBy;
  /** The "Open in app" link. */
  appLink: boolean;
  /** Where the app lives, when the embedder says so (else next to the module). */
  appUrl: string | null;
  /** Seconds each morph to the next seed takes, cycling forever (morphCycle.ts); null: off. */
  morph: number | null;
}

export interface WidgetConfig {
  params: ContourParams;
  seed: string;
  /** Via points set by hand (the `via` attribute), or null: the seed's draw. */
  viaPoints: ViaPoint[] | null;
  /** A track's keys (the `track`, `gap`, `kmax` attributes), or null: not a track. */
  track: TrackKeys | null;
  /** The retiming limits (`vmax` … `grip`), or null: the loop keeps its own timing. */
  retime: RetimeLimits | null;
  display: WidgetDisplay;
}

export interface AttributeReading {
  config: WidgetConfig;
  /** One sentence per attribute value that was replaced or needs saying. */
  problems: string[];
}

/** HTML folds attribute names to lower case: `T` arrives as `t`. */
export function attributeName(spec: ParamSpec): string {
  return spec.key.toLowerCase();
}

const CHOICES = {
  pacing: ["time", "length", "retimed"],
  theme: ["auto", "light", "dark"],
  mode: ["trail", "pen"],
  // The same list as render's COLOUR_BY_CHOICES; spelt out so that this module needs no painter code.
  colourBy: ["none", "speed", "curvature"],
} as const satisfies Record<string, readonly string[]> & { colourBy: readonly ColourBy[] };

export const DISPLAY_ATTRIBUTES = [
  "autoplay",
  "speed",
  "pacing",
  "controls",
  "theme",
  "mode",
  "colour-by",
  // Web authors type "color": the same attribute in American spelling.
  "color-by",
  "app-link",
  "no-app-link",
  "app-url",
  "morph",
] as const;

export const OBSERVED_ATTRIBUTES: readonly string[] = [
  "seed",
  ...PARAM_SPECS.map(attributeName),
  VIA_KEY,
  ...TRACK_KEYS,
  ...RETIME_KEYS,
  ...DISPLAY_ATTRIBUTES,
];

const TRUE = new Set(["", "true", "on", "yes", "1"]);
const FALSE = new Set(["false", "off", "no", "0"]);

/** Printable, bounded, and never markup-looking once in a console line. */
function quote(value: string): string {
  return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
}

type Get = (name: string) => string | null;

/** An on/off attribute's text as a boolean; null when it is neither. */
export function parseSwitch(raw: string, name: string): boolean | null {
  const text = raw.trim().toLowerCase();
  // A bare boolean attribute may also repeat its own name (controls="controls").
  if (TRUE.has(text) || text === name) return true;
  if (FALSE.has(text)) return false;
  return null;
}

function readSwitch(get: Get, name: string, fallback: boolean, problems: string[]): boolean {
  const raw = get(name);
  if (raw === null) return fallback;
  const value = parseSwitch(raw, name);
  if (value !== null) return value;
  problems.push(`${name}=${quote(raw)} is not on or off; using ${fallback ? "on" : "off"}`);
  return fallback;
}

function readChoice<T extends string>(get: Get, name: string, choices: readonly T[], problems: string[]): T {
  const raw = get(name);
  if (raw === null) return choices[0];
  const text = raw.trim().toLowerCase() as T;
  if (choices.includes(text)) return text;
  problems.push(`${name}=${quote(raw)} is not one of ${choices.join(", ")}; using ${choices[0]}`);
  return choices[0];
}

/** pacing: retimed by default when there are limits; retimed without them paces by time. */
function readPacing(get: Get, retimed: boolean, problems: string[]): Pacing {
  if (get("pacing") === null) return retimed ? "retimed" : "time";
  const pacing = readChoice(get, "pacing", CHOICES.pacing, problems);
  if (pacing !== "retimed" || retimed) return pacing;
  problems.push(`pacing="retimed" needs the limits of a retimed lap (a top speed vmax); using time`);
  return "time";
}

/** The values of `keys` given as attributes, as a link's first values (core's readers take them so). */
function texts(get: Get, keys: readonly string[]): Map<string, string> {
  const given = new Map<string, string>();
  for (const key of keys) {
    const raw = get(key);
    if (raw !== null) given.set(key, raw);
  }
  return given;
}

/** colour-by, or color-by where only that is given; colour-by wins when both disagree. */
function readColourBy(get: Get, problems: string[]): ColourBy {
  const british = get("colour-by");
  const american = get("color-by");
  if (british === null && american !== null) return readChoice(get, "color-by", CHOICES.colourBy, problems);
  const value = readChoice(get, "colour-by", CHOICES.colourBy, problems);
  if (american !== null && american.trim().toLowerCase() !== value) {
    problems.push(
      `color-by=${quote(american)} and colour-by=${quote(british ?? "")} disagree; using colour-by's ${value}`,
    );
  }
  return value;
}

function readSpeed(get: Get, problems: string[]): number {
  const raw = get("speed");
  if (raw === null) return SPEED_RANGE.default;
  const value = raw.trim() === "" ? NaN : Number(raw);
  const allowed = `allowed: a number from ${SPEED_RANGE.min} to ${SPEED_RANGE.max}`;
  if (!Number.isFinite(value)) {
    problems.push(`speed=${quote(raw)} is not a number; using ${SPEED_RANGE.default} (${allowed})`);
    return SPEED_RANGE.default;
  }
  const used = Math.min(SPEED_RANGE.max, Math.max(SPEED_RANGE.min, value));
  if (used !== value) problems.push(`speed=${quote(raw)} is out of range; using ${used} (${allowed})`);
  return used;
}

/** The `morph` attribute's range, in seconds, and what a bare `morph` means. */
export const MORPH_SECONDS = { min: 0.5, max: 3600, default: 8 } as const;

/** `morph="8s"` (or "8", "1500ms"): seconds per morph; off, absent or bad: null. */
function readMorph(get: Get, problems: string[]): number | null {
  const raw = get("morph");
  if (raw === null) return null;
  const text = raw.trim().toLowerCase();
  if (text === "" || text === "morph" || text === "on") return MORPH_SECONDS.default;
  if (FALSE.has(text) || text === "none") return null;
  const match = /^(\d+(?:\.\d+)?|\.\d+)(ms|s)?$/.exec(text);
  const seconds = match === null ? NaN : Number(match[1]) / (match[2] === "ms" ? 1000 : 1);
  if (seconds >= MORPH_SECONDS.min && seconds <= MORPH_SECONDS.max) return seconds;
  const allowed = `allowed: a time from ${MORPH_SECONDS.min}s to ${MORPH_SECONDS.max}s such as "8s", or off`;
  problems.push(`morph=${quote(raw)} is not a morph time; using off (${allowed})`);
  return null;
}

function readSeed(get: Get, freshSeed: () => string, problems: string[]): string {
  const raw = get("seed");
  if (raw === null) return freshSeed();
  if (raw === "") {
    const seed = freshSeed();
    problems.push(`seed is empty; using the random seed ${quote(seed)}`);
    return seed;
  }
  // Same rule as a share link: the first 64 characters (code points, not UTF-16 units).
  const { seed, problem } = truncateSeed(raw);
  if (problem !== undefined) problems.push(`${problem}: ${quote(seed)}`);
  const unusable = seedProblem(seed);
  if (unusable !== null) {
    const fresh = freshSeed();
    problems.push(`${unusable}; using the random seed ${quote(fresh)}`);
    return fresh;
  }
  // Markup in a seed is still a valid seed (docs/format.md: any string), and the app draws the same loop
  // for it; what matters is that it is only ever text. Say so, since it usually means a mistake.
  if (/[<>]/.test(seed))
    problems.push(`seed=${quote(seed)} contains markup; using it as plain text ${quote(seed)}, never as HTML`);
  return seed;
}

/** The configuration the attributes describe; `freshSeed` supplies a seed when none is given. */
export function readAttributes(get: Get, freshSeed: () => string): AttributeReading {
  const problems: string[] = [];
  const params = {} as ContourParams;
  let givenCount: number | null = null;
  for (const spec of PARAM_SPECS) {
    const raw = get(attributeName(spec));
    if (raw === null) {
      params[spec.name] = spec.default;
      continue;
    }
    const read = correctParam(spec.name, raw);
    params[spec.name] = read.value;
    if (spec.name === "viaPointCount") givenCount = read.value;
    if (read.problem !== undefined) problems.push(read.problem);
  }
  orderPairs(params, problems);
  const via = get(VIA_KEY);
  const viaPoints = via === null ? null : readViaInto(via, params, givenCount, problems);
  const track = readTrackQuery(texts(get, TRACK_KEYS), params, viaPoints !== null, problems);
  const retime = readRetimeQuery(texts(get, RETIME_KEYS), problems);
  const seed = readSeed(get, freshSeed, problems);
  const appUrl = get("app-url");
  const display: WidgetDisplay = {
    autoplay: readSwitch(get, "autoplay", true, problems),
    speed: readSpeed(get, problems),
    pacing: readPacing(get, retime !== null, problems),
    controls: readSwitch(get, "controls", false, problems),
    theme: readChoice(get, "theme", CHOICES.theme, problems),
    mode: readChoice(get, "mode", CHOICES.mode, problems),
    colourBy: readColourBy(get, problems),
    appLink: readSwitch(get, "app-link", true, problems) && !readSwitch(get, "no-app-link", false, problems),
    appUrl: appUrl === null || appUrl.trim() === "" ? null : appUrl.trim(),
    morph: readMorph(get, problems),
  };
  if (track !== null && display.morph !== null) {
    // The loops between two seeds are no tracks: a morph would draw centre lines without their edges.
    problems.push(`morph is off for a track: the loops between seeds are not tracks (allowed: morph without track)`);
    display.morph = null;
  }
  return { config: { params, seed, viaPoints, track, retime, display }, problems };
}

/** The share query of a configuration: what "Open in app" and contour-change carry, and the regenerate key. */
export function queryOf(config: WidgetConfig): string {
  return toQuery(config.params, config.seed, config.viaPoints, { track: config.track, retime: config.retime });
}
