// Issue 24, item 3: what the package hands out cannot be changed. `LIMITS.maxViaPoints = 5` was
// accepted and every later generate in the process obeyed it; `loop.contour.length = 1` made toSVG
// and toJSON write a length the contour does not have. The exported tables are frozen all through,
// and a contour's fields are getters over its data: assigning one throws (these modules are
// strict) and changes nothing.

import { describe, expect, it } from "vitest";
import * as core from "../../../src/core/index.ts";
import {
  DEFAULT_PARAMS,
  LIMITS,
  ORDERED_PAIRS,
  PARAM_SPEC,
  PARAM_SPECS,
  TRAJECTORY_COLUMNS,
  contourFromData,
  contourTransfer,
  generate,
  generatedFromData,
  generatedTransfer,
  resolveParams,
  toJSON,
  toSVG,
} from "../../../src/core/index.ts";

/** Every object reachable from `value` that is not frozen, by path. */
function unfrozen(value: unknown, path: string, out: string[] = [], seen = new Set<unknown>()): string[] {
  if (value === null || typeof value !== "object" || seen.has(value)) return out;
  seen.add(value);
  if (!Object.isFrozen(value)) out.push(path);
  for (const key of Object.keys(value)) unfrozen((value as Record<string, unknown>)[key], `${path}.${key}`, out, seen);
  return out;
}

describe("the exported constants", () => {
  it("are frozen all through, every one of them", () => {
    const objects = Object.entries(core).filter(([, v]) => v !== null && typeof v === "object");
    expect(objects.map(([name]) => name)).toEqual(
      expect.arrayContaining([
        "DEFAULT_PARAMS",
        "LIMITS",
        "ORDERED_PAIRS",
        "PARAM_SPEC",
        "PARAM_SPECS",
        "TRAJECTORY_COLUMNS",
      ]),
    );
    expect(objects.flatMap(([name, value]) => unfrozen(value, name))).toEqual([]);
  });

  it("refuse every change, and the generator keeps its own ranges", () => {
    const before = generate({}, "frozen-lake-1");
    expect(() => {
      (LIMITS as { maxViaPoints: number }).maxViaPoints = 5;
    }).toThrow(TypeError);
    expect(() => {
      (PARAM_SPECS[0] as { max: number }).max = 3;
    }).toThrow(TypeError);
    expect(() => {
      (PARAM_SPEC.stepSize as { default: number }).default = 1;
    }).toThrow(TypeError);
    expect(() => {
      (DEFAULT_PARAMS as { viaPointCount: number }).viaPointCount = 9;
    }).toThrow(TypeError);
    expect(() => (ORDERED_PAIRS as unknown as string[][]).push(["x", "y"])).toThrow(TypeError);
    expect(() => {
      (ORDERED_PAIRS[0] as unknown as string[])[1] = "maxY";
    }).toThrow(TypeError);
    expect(() => (TRAJECTORY_COLUMNS as unknown as string[]).reverse()).toThrow(TypeError);
    expect(LIMITS.maxViaPoints).toBe(10_000);
    expect(PARAM_SPECS[0].max).toBe(10_000);
    expect(resolveParams({ viaPointCount: 9000 }).viaPointCount).toBe(9000);
    expect(toJSON(generate({}, "frozen-lake-1"))).toBe(toJSON(before));
  });
});

describe("a generated loop", () => {
  const loop = generate({ randPointCount: 3 }, "misty-heron-42");
  const contour = loop.contour;

  /** The result's own parts, frozen all through (the contour is checked below: it is a facade). */
  const parts = (g: typeof loop, name: string) =>
    Object.isFrozen(g)
      ? (["params", "viaPoints", "randomPoints"] as const).flatMap((k) => unfrozen(g[k], `${name}.${k}`))
      : [name];

  it("is frozen, its random points, via points, params and box too", () => {
    expect(loop.randomPoints).toHaveLength(3);
    expect(parts(loop, "loop")).toEqual([]);
    expect(unfrozen(contour.viaPoints, "viaPoints")).toEqual([]);
    expect(Object.isFrozen(contour.bounds)).toBe(true);
    expect(() => {
      (loop.randomPoints[0] as { x: number }).x = 0;
    }).toThrow(TypeError);
    const back = generatedFromData(structuredClone(generatedTransfer(loop).data));
    expect(parts(back, "back")).toEqual([]);
  });

  it("has a contour whose fields throw on assignment and keep their values", () => {
    const length = contour.length;
    const json = toJSON(loop);
    const svg = toSVG(contour);
    const fields = ["length", "period", "stepSize", "viaPointCount", "viaPoints", "bounds"] as const;
    for (const field of fields) {
      const value = contour[field];
      expect(() => {
        (contour as unknown as Record<string, unknown>)[field] = 1;
      }, field).toThrow(TypeError);
      expect(contour[field]).toBe(value);
    }
    expect(() => {
      (contour.bounds as { minX: number }).minX = 0;
    }).toThrow(TypeError);
    expect(contour.length).toBe(length);
    expect(toJSON(loop)).toBe(json);
    expect(toSVG(contour)).toBe(svg);
    expect(contour.lengthAt(contour.period - 1e-9)).toBeCloseTo(length, 3);
  });

  it("has the same getters on a contour rehydrated from its data", () => {
    const copy = contourFromData(structuredClone(contourTransfer(contour).data));
    expect(() => {
      (copy as unknown as { length: number }).length = 1;
    }).toThrow(TypeError);
    expect(copy.length).toBe(contour.length);
    expect(copy.bounds).toEqual(contour.bounds);
    expect(copy.viaPoints).toEqual(contour.viaPoints);
  });
});
