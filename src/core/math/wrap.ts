/**
 * value modulo period, into [0, period), negative values too. For very large |value| the
 * product floor(value / period) · period rounds, and the remainder can land just outside the
 * range; it is folded back rather than trusted.
 */
export function wrapModulo(value: number, period: number): number {
  if (!(period > 0) || !Number.isFinite(value)) return 0;
  let r = value - Math.floor(value / period) * period;
  if (r < 0) r += period;
  return r >= 0 && r < period ? r : 0;
}
