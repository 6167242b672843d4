// The table-export fields' checks: a value out of range is named with the range, never used.

import { describe, expect, it } from "vitest";
import { lapRule, numberProblem, TRAJECTORY_ROWS } from "../../../src/app/panel/tableFields.ts";
import { formatFigure } from "../../../src/app/stage/statsBox.ts";

describe("table export fields", () => {
  it("accept rows from 1 to a million, whole numbers only, and name what they refuse", () => {
    expect(numberProblem(1, TRAJECTORY_ROWS)).toBeNull();
    expect(numberProblem(1_000_000, TRAJECTORY_ROWS)).toBeNull();
    expect(numberProblem(0, TRAJECTORY_ROWS)).toBe("rows must be a whole number from 1 to 1000000, got 0");
    expect(numberProblem(2.5, TRAJECTORY_ROWS)).toBe("rows must be a whole number from 1 to 1000000, got 2.5");
    expect(numberProblem(NaN, TRAJECTORY_ROWS)).toBe("rows must be a whole number from 1 to 1000000, got NaN");
    expect(numberProblem(Infinity, TRAJECTORY_ROWS)).toContain("got Infinity");
    expect(numberProblem("12", TRAJECTORY_ROWS)).toContain("got 12");
  });

  it("take a lap duration within core's range around n·T", () => {
    const rule = lapRule(50);
    expect(numberProblem(60, rule)).toBeNull();
    expect(numberProblem(50e-9, rule)).toBeNull();
    expect(numberProblem(50e9, rule)).toBeNull();
    expect(numberProblem(-3, rule)).toBe(`lap duration (s) must be a number from ${50 / 1e9} to ${50 * 1e9}, got -3`);
    expect(numberProblem(0, rule)).not.toBeNull();
  });

  it("write figures to five digits, with ∞ for a stall's curvature", () => {
    expect(formatFigure(488.2371)).toBe("488.24");
    expect(formatFigure(Infinity)).toBe("∞");
    expect(formatFigure(0)).toBe("0");
    expect(formatFigure(1.5e-7)).toBe("1.500e-7");
    expect(formatFigure(-2.5e8)).toBe("-2.500e+8");
  });
});
