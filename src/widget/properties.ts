// Reflecting properties: element.n = 7 is <quintic-loop n="7">, and reading a property gives
// the value in use (after correction), not the attribute's text.

import { PARAM_SPECS, VIA_KEY } from "../core/index.ts";
import { writeVia } from "../core/internal.ts";
import { attributeName, parseSwitch, type WidgetConfig } from "./attributes.ts";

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
  reflect("autoplay", "autoplay", (c) => c.display.autoplay, toSwitch("autoplay", "on", "off"));
  reflect("speed", "speed", (c) => c.display.speed, asText);
  reflect("pacing", "pacing", (c) => c.display.pacing, asText);
  reflect("controls", "controls", (c) => c.display.controls, toSwitch("controls", "", null));
  reflect("theme", "theme", (c) => c.display.theme, asText);
  reflect("mode", "mode", (c) => c.display.mode, asText);
  reflect("colourBy", "colour-by", (c) => c.display.colourBy, asText);
  reflect("colorBy", "colour-by", (c) => c.display.colourBy, asText);
  reflect("morph", "morph", (c) => (c.display.morph === null ? "off" : `${c.display.morph}s`), asText);
  return names;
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
