// Issue 24, item 1: a parameter or option name a function does not know is an error naming the key
// and the name most likely meant, in every function that takes parameters or options. Ignored, it
// would give the defaults: a wrong loop without a word (generate({ n: 7 }) drew 5 via points).

import { describe, expect, it } from "vitest";
import {
  DEFAULT_PARAMS,
  correctParam,
  drawViaPoints,
  generate,
  replaceViaPoints,
  resolveParams,
  sampleTrajectory,
  toQuery,
  toSVG,
  toTrajectoryCSV,
  toTrajectoryJSON,
  trajectoryCSVChunks,
  trajectoryJSONChunks,
  withViaPoints,
} from "../../../src/core/index.ts";
import { nearestName } from "../../../src/core/params/names.ts";

const loop = generate({}, "misty-heron-42");
const N_HINT = "unknown parameter n; did you mean viaPointCount (n in a link)?";

describe("unknown parameter names", () => {
  const takingParams: [string, (params: object) => unknown][] = [
    ["generate", (p) => generate(p, "s")],
    ["generate with via points", (p) => generate(p, "s", loop.viaPoints)],
    ["resolveParams", (p) => resolveParams(p)],
    ["toQuery", (p) => toQuery(p, "s")],
    ["drawViaPoints", (p) => drawViaPoints(p, "s")],
  ];

  it.each(takingParams)("%s: a link's key names the parameter it stands for", (_, call) => {
    expect(() => call({ n: 7 })).toThrow(TypeError);
    expect(() => call({ n: 7 })).toThrow(N_HINT);
    expect(() => call({ T: 2 })).toThrow("unknown parameter T; did you mean stepSize (T in a link)?");
    expect(() => call({ x0: -5 })).toThrow("unknown parameter x0; did you mean minX (x0 in a link)?");
  });

  it.each(takingParams)("%s: a typo, the seed's constant and a stray argument name the parameter meant", (_, call) => {
    expect(() => call({ viaPointcount: 7 })).toThrow("unknown parameter viaPointcount; did you mean viaPointCount?");
    expect(() => call({ velTresh: 7 })).toThrow("unknown parameter velTresh; did you mean velThresh?");
    expect(() => call({ STEP_SIZE: 2 })).toThrow(
      "unknown parameter STEP_SIZE; did you mean stepSize (the seed's STEP_SIZE)?",
    );
    expect(() => call({ seed: "x" })).toThrow("unknown parameter seed (the seed is an argument of its own");
    expect(() => call({ colour: "red" })).toThrow(/^unknown parameter colour \(parameters: viaPointCount, /);
    expect(() => call({ "a b": 1 })).toThrow(/^unknown parameter "a b" \(parameters: /);
  });

  it("accepts every parameter by its name, the result's own params included", () => {
    expect(resolveParams({ ...DEFAULT_PARAMS, viaPointCount: 7 }).viaPointCount).toBe(7);
    expect(generate(loop.params, "s").params).toEqual(loop.params);
    expect(resolveParams({ stepSize: undefined })).toEqual(DEFAULT_PARAMS);
    // Only own keys count: an inherited one is not a key of the object passed.
    expect(resolveParams(Object.create({ n: 7 }) as object)).toEqual(DEFAULT_PARAMS);
    expect(() => resolveParams([] as never)).toThrow(/params must be an object of contour parameters, got an array/);
  });

  it("correctParam names the parameter meant as well", () => {
    expect(() => correctParam("n" as never, "7")).toThrow(N_HINT);
    expect(correctParam("viaPointCount", "7")).toEqual({ value: 7 });
  });
});

describe("unknown option names", () => {
  const trajectory: [string, (options: object) => unknown][] = [
    ["sampleTrajectory", (o) => sampleTrajectory(loop.contour, o as never)],
    ["toTrajectoryCSV", (o) => toTrajectoryCSV(loop, o as never)],
    ["toTrajectoryJSON", (o) => toTrajectoryJSON(loop, o as never)],
    ["trajectoryCSVChunks", (o) => trajectoryCSVChunks(loop, o as never)],
    ["trajectoryJSONChunks", (o) => trajectoryJSONChunks(loop, o as never)],
  ];

  it.each(trajectory)("%s refuses a misspelt option, naming the one meant", (_, call) => {
    expect(() => call({ count: 10, by: "time", duraton: 60 })).toThrow(
      "unknown option duraton in options; did you mean duration?",
    );
    expect(() => call({ cout: 10, by: "time" })).toThrow("unknown option cout in options; did you mean count?");
    expect(() => call({ count: 10, by: "time", rows: 5 })).toThrow(
      "unknown option rows in options (options: count, by, duration)",
    );
    expect(call({ count: 3, by: "length" })).toBeTruthy();
  });

  it("toSVG refuses a misspelt option, on screen and on a plotter page", () => {
    expect(() => toSVG(loop.contour, { tolerence: 0.1 } as never)).toThrow(
      "unknown option tolerence in options; did you mean tolerance?",
    );
    expect(() => toSVG(loop.contour, { showViaPoint: true } as never)).toThrow(/did you mean showViaPoints\?$/);
    expect(() => toSVG(loop.contour, { size: "A4", margn: 5 } as never)).toThrow(
      "unknown option margn in options; did you mean margin?",
    );
    expect(() => toSVG(loop.contour, { size: "A4", strokewidth: 0.5 } as never)).toThrow(/did you mean strokeWidth\?$/);
    expect(() => toSVG(loop.contour, { colour: "red" } as never)).toThrow(
      /^unknown option colour in options \(options: /,
    );
    expect(() => toSVG(loop.contour, [] as never)).toThrow(/options must be an object of options, got an array/);
    expect(toSVG(loop.contour, { tolerance: 0.1, width: 400 })).toContain("<svg");
  });

  it("replaceViaPoints and withViaPoints refuse a misspelt option", () => {
    const change = [{ index: 0, point: { ...loop.viaPoints[0], x: 1 } }];
    expect(() => replaceViaPoints(loop.contour, change, { reused: true } as never)).toThrow(
      "unknown option reused in options; did you mean reuse?",
    );
    expect(() => withViaPoints(loop, loop.viaPoints, { copy: true } as never)).toThrow(
      "unknown option copy in options (options: reuse)",
    );
  });
});

describe("nearestName", () => {
  it("finds a near spelling and nothing for a far one", () => {
    expect(nearestName("tolerence", ["tolerance", "width"])).toBe("tolerance");
    expect(nearestName("WIDTH", ["tolerance", "width"])).toBe("width");
    expect(nearestName("zzz", ["by", "count"])).toBeNull();
    expect(nearestName("x", [])).toBeNull();
  });
});
