// What the two SVG writers share: how coordinates are rounded and which colours pass.

import { show } from "../params.ts";

/** Coordinates are written with 3 decimals. */
export const DECIMALS = 3;
/** Coordinates are rounded to 0.001: at most this far from where they were. */
export const ROUNDING = 0.5e-3 * Math.SQRT2;
const COLOR = /^(#[0-9a-fA-F]{3,8}|[a-zA-Z]{1,20}|(rgb|hsl)a?\([0-9.,%\s]{1,40}\))$/;

/** A CSS colour that cannot break out of an attribute, or the fallback when absent. */
export function checkColor(name: string, value: string | undefined, fallback: string): string {
  if (value === undefined) return fallback;
  if (typeof value !== "string" || !COLOR.test(value)) {
    throw new TypeError(`${name} must be a CSS colour such as "#1d4ed8" or "black", got ${show(value)}`);
  }
  return value;
}
