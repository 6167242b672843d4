// One rule for a number typed by hand into any field, beside the nine parameters' own: a value
// out of range (or fractional where whole numbers are wanted) becomes the nearest allowed one,
// text that is no number changes nothing, and either way one sentence names the field, what was
// typed, the value used or kept and the range. The app's panel reads every number field with it.

import { isDecimal } from "./decimal.ts";

/** A field's name as shown beside it and the values it takes. */
export interface NumberRule {
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly integer?: boolean;
  /** The lower end is excluded (0 < w): a value at or below it is refused, not moved. */
  readonly open?: boolean;
}

/** The allowed values in words, as describeRange words a parameter's: "a whole number from 1 to 10". */
export function describeNumberRule(rule: Pick<NumberRule, "min" | "max" | "integer" | "open">): string {
  if (rule.open) return `${rule.integer ? "a whole number" : "a number"} above ${rule.min}, up to ${rule.max}`;
  return `${rule.integer ? "a whole number" : "a number"} from ${rule.min} to ${rule.max}`;
}

/**
 * The nearest allowed value to a finite number (rounded first when whole numbers are wanted); an
 * open rule's lower end is returned as it is for the caller to refuse.
 */
export function nearestInRule(rule: NumberRule, value: number): number {
  const v = Math.min(rule.max, Math.max(rule.min, rule.integer ? Math.round(value) : value));
  return v === 0 ? 0 : v; // no −0 from Math.round(−0.4)
}

/**
 * What typed `text` means under `rule`: the value to use (null: not a number, keep `kept`) and
 * the sentence to show, or null when the text was an allowed value as it stands.
 */
export function readNumberField(
  rule: NumberRule,
  text: string,
  kept: number,
): { value: number | null; note: string | null } {
  const typed = text.trim();
  const allowed = `(allowed: ${describeNumberRule(rule)})`;
  if (!isDecimal(typed)) {
    const shown = JSON.stringify(typed.length > 20 ? `${typed.slice(0, 20)}…` : typed);
    return { value: null, note: `${rule.label}: ${shown} is not a number; keeping ${kept} ${allowed}` };
  }
  const raw = Number(typed);
  if (rule.open && raw <= rule.min) {
    return { value: null, note: `${rule.label}: ${typed} is out of range; keeping ${kept} ${allowed}` };
  }
  const value = nearestInRule(rule, raw);
  if (value === raw) return { value, note: null };
  const why = !Number.isFinite(raw) || raw < rule.min || raw > rule.max ? "is out of range" : "is not a whole number";
  const shown = typed.length > 24 ? `${typed.slice(0, 24)}…` : typed;
  return { value, note: `${rule.label}: ${shown} ${why}; using ${value} ${allowed}` };
}
