// Reflecting properties: element.n = 7 is <quintic-loop n="7">, and reading a property gives
// the value in use (after correction), not the attribute's text. Their types are
// ReflectedProperties; installReflectedProperties defines them at run time.

import { PARAM_SPECS, VIA_KEY, type ViaPoint } from "../core/index.ts";
import { writeVia } from "../core/internal.ts";
import type { ColourBy, DrawMode, Pacing } from "../render/index.ts";
import { attributeName, parseSwitch, type ThemeChoice, type WidgetConfig } from "./attributes.ts";

/** What a contour parameter's property takes: a number or the attribute's text (null removes it). */
type NumberInput = number | string | null;

/**
 * The attributes as properties (QuinticLoopElement has them all). Each setter writes the
 * attribute, so the same rules, corrections and warnings apply; each getter reads the value in
 * use. Setting null (or undefined) removes the attribute: the default again.
 */
export interface ReflectedProperties {
  /** The seed, 1 to 64 characters (a random word when the attribute is absent). */
  get seed(): string;
  set seed(value: string | null);
  /** n: via points the contour visits, a whole number from 1 to 10 000 (default 5). */
  get n(): number;
  set n(value: NumberInput);
  /** r: random points drawn on the contour, 0 to 100 000 (default 2). */
  get r(): number;
  set r(value: NumberInput);
  /** T: time from one via point to the next, 0.001 to 10 000 (default 10). */
  get T(): number;
  set T(value: NumberInput);
  /** x0: the smallest via point x, a whole number within ±1 000 000 (default 0). */
  get x0(): number;
  set x0(value: NumberInput);
  /** x1: the largest via point x (default 800). */
  get x1(): number;
  set x1(value: NumberInput);
  /** y0: the smallest via point y (default 0). */
  get y0(): number;
  set y0(value: NumberInput);
  /** y1: the largest via point y (default 600). */
  get y1(): number;
  set y1(value: NumberInput);
  /** v: via velocities are drawn in [−v, v], 0 to 100 000 (default 500). */
  get v(): number;
  set v(value: NumberInput);
  /** a: via accelerations are drawn in [−a, a], 0 to 100 000 (default 100). */
  get a(): number;
  set a(value: NumberInput);
  /**
   * The via points set by hand, as the link's `via` text (x,y,vx,vy,ax,ay;…), or null: the
   * seed's draw. Set the text or an array of { x, y, vx, vy, ax, ay } (1 to 1 000 of them).
   */
  get via(): string | null;
  set via(value: string | readonly ViaPoint[] | null);
  /** A track's width w, 0 < w ≤ 100 000 (n from 3 to 100), or null: not a track. */
  get track(): number | null;
  set track(value: NumberInput);
  /** The track's gap g, 0 ≤ g ≤ 100 000 (default 0), or null: not a track. */
  get gap(): number | null;
  set gap(value: NumberInput);
  /** The track's curvature cap, 0 < kmax ≤ 1 000 000, or null: none (or not a track). */
  get kmax(): number | null;
  set kmax(value: NumberInput);
  /** The retimed lap's top speed, 1e-9 to 1e9, or null: the loop keeps its own timing. */
  get vmax(): number | null;
  set vmax(value: NumberInput);
  /** The lateral acceleration limit (with vmax), or null: none. */
  get alat(): number | null;
  set alat(value: NumberInput);
  /** The forward acceleration limit (with vmax), or null: none. */
  get along(): number | null;
  set along(value: NumberInput);
  /** The braking limit (with vmax; along's value when not given), or null: none. */
  get adec(): number | null;
  set adec(value: NumberInput);
  /** "box" or "ellipse" (needs alat and along) while retimed, else null. */
  get grip(): "box" | "ellipse" | null;
  set grip(value: "box" | "ellipse" | null);
  /** Whether it starts playing (default true; false under prefers-reduced-motion too). */
  get autoplay(): boolean;
  set autoplay(value: boolean | "on" | "off" | null);
  /** Laps per 12 s, 0.05 to 8 (default 1). */
  get speed(): number;
  set speed(value: number | string | null);
  /**
   * "time" (the loop's own pace), "length" (constant speed along the curve) or "retimed" (the
   * pace of the lap the limits allow: the default when vmax is given).
   */
  get pacing(): Pacing;
  set pacing(value: Pacing | null);
  /** The small play / new seed / speed / Record bar (default false). */
  get controls(): boolean;
  set controls(value: boolean | null);
  /** "auto" (the page's colour scheme), "light" or "dark". */
  get theme(): ThemeChoice;
  set theme(value: ThemeChoice | null);
  /** "trail" (the whole loop and a fading trail) or "pen" (the loop drawn behind the point). */
  get mode(): DrawMode;
  set mode(value: DrawMode | null);
  /** Colour the loop by "speed" or "curvature" (a perceptual map, with a legend), or "none". */
  get colourBy(): ColourBy;
  set colourBy(value: ColourBy | null);
  /** colourBy, as web authors spell it. */
  get colorBy(): ColourBy;
  set colorBy(value: ColourBy | null);
  /**
   * Morph to the next seed, then the next, forever, while it plays: "off", or the time each morph
   * takes ("8s"). Set a time ("8s", "1500ms"; 0.5 s to 3600 s), a number of seconds, true (8 s)
   * or false / "off".
   */
  get morph(): string;
  set morph(value: string | number | boolean | null);
}

/**
 * Defines the properties on `prototype`, reading through `config` (the element's current
 * configuration). Returns their names, for upgrading values set before the element was defined.
 */
export function installReflectedProperties<E extends Element>(
  prototype: E,
  config: (element: E) => WidgetConfig,
): string[] {
  const names: string[] = [];
  const asText = (value: unknown) => String(value);
  const viaText = (value: unknown) => (Array.isArray(value) ? viaOfArray(value) : String(value));
  // Not truthiness: el.autoplay = "off" must mean off. Text goes by the attribute's own rules;
  // text that is neither stays as given, so the attribute reader warns about it.
  const toSwitch = (name: string, on: string, off: string | null) => (value: unknown) => {
    const parsed = typeof value === "boolean" ? value : parseSwitch(String(value), name);
    return parsed === null ? String(value) : parsed ? on : off;
  };
  const reflect = (
    property: string,
    attribute: string,
    get: (c: WidgetConfig) => unknown,
    toAttribute: (value: unknown) => string | null,
  ) => {
    names.push(property);
    Object.defineProperty(prototype, property, {
      configurable: true,
      enumerable: true,
      get(this: E) {
        return get(config(this));
      },
      set(this: E, value: unknown) {
        const text = value === null || value === undefined ? null : toAttribute(value);
        if (text === null) this.removeAttribute(attribute);
        else this.setAttribute(attribute, text);
      },
    });
  };
  reflect("seed", "seed", (c) => c.seed, asText);
  for (const spec of PARAM_SPECS) reflect(spec.key, attributeName(spec), (c) => c.params[spec.name], asText);
  // el.via: the `via` text of the via points in use (null: the seed's draw); set it to a `via`
  // text or an array of via points. Whatever is set is read by the attribute's rules, which warn.
  reflect(VIA_KEY, VIA_KEY, (c) => (c.viaPoints === null ? null : writeVia(c.viaPoints)), viaText);
  reflect("track", "track", (c) => c.track?.width ?? null, asText);
  reflect("gap", "gap", (c) => c.track?.gap ?? null, asText);
  reflect("kmax", "kmax", (c) => c.track?.kmax ?? null, asText);
  reflect("vmax", "vmax", (c) => c.retime?.vmax ?? null, asText);
  reflect("alat", "alat", (c) => c.retime?.alat ?? null, asText);
  reflect("along", "along", (c) => c.retime?.along ?? null, asText);
  reflect("adec", "adec", (c) => (c.retime === null ? null : (c.retime.adec ?? c.retime.along ?? null)), asText);
  reflect("grip", "grip", (c) => (c.retime === null ? null : (c.retime.grip ?? "box")), asText);
  reflect("autoplay", "autoplay", (c) => c.display.autoplay, toSwitch("autoplay", "on", "off"));
  reflect("speed", "speed", (c) => c.display.speed, asText);
  reflect("pacing", "pacing", (c) => c.display.pacing, asText);
  reflect("controls", "controls", (c) => c.display.controls, toSwitch("controls", "", null));
  reflect("theme", "theme", (c) => c.display.theme, asText);
  reflect("mode", "mode", (c) => c.display.mode, asText);
  reflect("colourBy", "colour-by", (c) => c.display.colourBy, asText);
  reflect("colorBy", "colour-by", (c) => c.display.colourBy, asText);
  // A number is seconds; true / false switch it on (8 s) and off; text goes by the attribute's rules.
  const morphText = (value: unknown) =>
    typeof value === "number" ? `${value}s` : typeof value === "boolean" ? (value ? "on" : "off") : String(value);
  reflect("morph", "morph", (c) => (c.display.morph === null ? "off" : `${c.display.morph}s`), morphText);
  return names;
}

/**
 * Properties set on the element before it was defined (a classic script runs before the module)
 * are its own and shadow the prototype's accessors: move each through its accessor, so that it
 * becomes the attribute it means.
 */
export function upgradeProperties(element: Element, names: readonly string[]): void {
  const own = element as unknown as Record<string, unknown>;
  for (const name of names) {
    if (Object.prototype.hasOwnProperty.call(element, name)) {
      const value = own[name];
      delete own[name];
      own[name] = value;
    }
  }
}

/**
 * An array of via points as `via` text, never throwing: whatever is not a number is written as it
 * comes (String), so that the reader names the tuple and ignores the key, as it would in a link.
 */
function viaOfArray(points: readonly unknown[]): string {
  const text = (v: unknown) => (Object.is(v, -0) ? "-0" : String(v));
  return points
    .map((p) => {
      const q = (p ?? {}) as Record<string, unknown>;
      return [q.x, q.y, q.vx, q.vy, q.ax, q.ay].map(text).join(",");
    })
    .join(";");
}
