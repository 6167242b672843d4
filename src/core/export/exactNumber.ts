/** Shortest text that reads back as the same double (ECMAScript fixes it, so every engine agrees). */
export function exactNumber(v: number): string {
  return Object.is(v, -0) ? "0" : String(v);
}

/** v rounded to `decimals` places, without trailing zeros. */
export function roundedNumber(v: number, decimals: number): string {
  const text = v.toFixed(decimals);
  const trimmed = text.includes(".") ? text.replace(/0+$/, "").replace(/\.$/, "") : text;
  return trimmed === "-0" ? "0" : trimmed;
}
