// The table-export fields' rules, read by the panel's one rule for number fields (core's
// readNumberField): out of range, the nearest allowed value and a sentence with the range.

import { describe, expect, it } from "vitest";
import { readNumberField } from "../../../src/core/internal.ts";
import { lapRule, TRAJECTORY_ROWS } from "../../../src/app/panel/tableFields.ts";
import { formatFigure } from "../../../src/app/stage/statsBox.ts";

describe("table export fields", () => {
  it("take rows from 1 to a million, whole numbers only, and name what they correct", () => {
    expect(readNumberField(TRAJECTORY_ROWS, "1", 500)).toEqual({ value: 1, note: null });
    expect(readNumberField(TRAJECTORY_ROWS, "1000000", 500)).toEqual({ value: 1_000_000, note: null });
    expect(readNumberField(TRAJECTORY_ROWS, "0", 500)).toEqual({
      value: 1,
      note: "rows: 0 is out of range; using 1 (allowed: a whole number from 1 to 1000000)",
    });
    expect(readNumberField(TRAJECTORY_ROWS, "2.5", 500).note).toBe(
      "rows: 2.5 is not a whole number; using 3 (allowed: a whole number from 1 to 1000000)",
    );
    expect(readNumberField(TRAJECTORY_ROWS, "1e999", 500)).toMatchObject({ value: 1_000_000 });
    expect(readNumberField(TRAJECTORY_ROWS, "NaN", 500)).toEqual({
      value: null,
      note: 'rows: "NaN" is not a number; keeping 500 (allowed: a whole number from 1 to 1000000)',
    });
  });

  it("take a lap duration within core's range around n·T", () => {
    const rule = lapRule(50);
    expect(readNumberField(rule, "60", 50).note).toBeNull();
    expect(readNumberField(rule, "5e-8", 50).note).toBeNull();
    expect(readNumberField(rule, "50e9", 50).note).toBeNull();
    expect(readNumberField(rule, "-3", 60)).toEqual({
      value: 50 / 1e9,
      note: `lap duration (s): -3 is out of range; using ${50 / 1e9} (allowed: a number from ${50 / 1e9} to ${50 * 1e9})`,
    });
  });

  it("write figures to five digits, with ∞ for a stall's curvature", () => {
    expect(formatFigure(488.2371)).toBe("488.24");
    expect(formatFigure(Infinity)).toBe("∞");
    expect(formatFigure(0)).toBe("0");
    expect(formatFigure(1.5e-7)).toBe("1.500e-7");
    expect(formatFigure(-2.5e8)).toBe("-2.500e+8");
  });
});
