// Reflecting properties: element.n = 7 is <quintic-loop n="7">, and reading a property gives
// the value in use (after correction), not the attribute's text.

import { PARAM_SPECS } from "../core/index.ts";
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
  reflect("autoplay", "autoplay", (c) => c.display.autoplay, toSwitch("autoplay", "on", "off"));
  reflect("speed", "speed", (c) => c.display.speed, asText);
  reflect("pacing", "pacing", (c) => c.display.pacing, asText);
  reflect("controls", "controls", (c) => c.display.controls, toSwitch("controls", "", null));
  reflect("theme", "theme", (c) => c.display.theme, asText);
  reflect("mode", "mode", (c) => c.display.mode, asText);
  return names;
}
