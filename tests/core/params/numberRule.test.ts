// The one rule for a number typed into a field: nearest allowed value with a sentence, or
// nothing changed with a sentence, never NaN, never markup.

import { describe, expect, it } from "vitest";
import { describeNumberRule, nearestInRule, readNumberField } from "../../../src/core/internal.ts";

const SPEED = { label: "speed", min: 0.05, max: 8 };
const COUNT = { label: "m", min: 1, max: 100, integer: true };

describe("readNumberField", () => {
  it("takes an allowed value as it is, without a sentence", () => {
    expect(readNumberField(SPEED, " 1.23 ", 1)).toEqual({ value: 1.23, note: null });
    expect(readNumberField(COUNT, "100", 5)).toEqual({ value: 100, note: null });
  });

  it("replaces a value out of range or fractional by the nearest allowed one, saying so with the range", () => {
    expect(readNumberField(SPEED, "1e9", 1)).toEqual({
      value: 8,
      note: "speed: 1e9 is out of range; using 8 (allowed: a number from 0.05 to 8)",
    });
    expect(readNumberField(SPEED, "-1", 1).value).toBe(0.05);
    expect(readNumberField(SPEED, "1e999", 1).value).toBe(8);
    expect(readNumberField(COUNT, "2.5", 5)).toEqual({
      value: 3,
      note: "m: 2.5 is not a whole number; using 3 (allowed: a whole number from 1 to 100)",
    });
  });

  it("keeps the value in use for text that is no number, quoting it short", () => {
    for (const text of ["", "abc", "12abc", "0x10", "Infinity", "<b>1</b>"])
      expect(readNumberField(SPEED, text, 1)).toEqual({
        value: null,
        note: `speed: ${JSON.stringify(text)} is not a number; keeping 1 (allowed: a number from 0.05 to 8)`,
      });
    expect(readNumberField(SPEED, "9".repeat(40) + "x", 1).note).toContain("…");
  });

  it("words a range as describeRange does, and never gives −0", () => {
    expect(describeNumberRule(COUNT)).toBe("a whole number from 1 to 100");
    expect(Object.is(nearestInRule({ label: "x", min: -1, max: 1, integer: true }, -0.4), 0)).toBe(true);
  });
});
