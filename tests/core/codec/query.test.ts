import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  DEFAULT_PARAMS,
  PARAM_SPECS,
  correctParam,
  generate,
  parseQuery,
  resolveParams,
  toQuery,
} from "../../../src/core/index.ts";
import { params } from "../../support/arbitraries.ts";

describe("toQuery / parseQuery", () => {
  it("round-trips every valid state with no problems", () => {
    fc.assert(
      fc.property(params(10_000), fc.string({ minLength: 1, maxLength: 64 }), (p, s) => {
        const parsed = parseQuery(toQuery(p, s));
        expect(parsed.problems).toEqual([]);
        expect(parsed.params).toEqual(p);
        expect(parsed.seed).toBe(s);
      }),
      { numRuns: 500 },
    );
  });

  it("omits defaults and always carries the seed", () => {
    expect(toQuery(DEFAULT_PARAMS, "misty-heron-42")).toBe("seed=misty-heron-42");
    expect(toQuery({ ...DEFAULT_PARAMS, viaPointCount: 7, stepSize: 0.5 }, "a b")).toBe("seed=a+b&n=7&T=0.5");
    expect(parseQuery("?seed=x").params).toEqual(DEFAULT_PARAMS);
  });

  it("reads SPEC.md's keys", () => {
    const q = parseQuery("seed=s&n=9&r=3&T=2.5&x0=-10&x1=10&y0=-5&y1=5&v=7&a=8&fv=1");
    expect(q.problems).toEqual([]);
    expect(q.params).toEqual({
      viaPointCount: 9,
      randPointCount: 3,
      stepSize: 2.5,
      minX: -10,
      maxX: 10,
      minY: -5,
      maxY: 5,
      velThresh: 7,
      accThresh: 8,
    });
    expect(PARAM_SPECS.map((s) => s.key)).toEqual(["n", "r", "T", "x0", "x1", "y0", "y1", "v", "a"]);
  });

  it("corrects hostile values to the nearest valid state and says why", () => {
    const q = parseQuery("seed=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&n=abc&T=-1&r=1e999&x0=900&x1=100&v=2.6&zzz=1");
    expect(q.seed).toBe("<img src=x onerror=alert(1)>");
    expect(q.params.viaPointCount).toBe(5);
    expect(q.params.stepSize).toBe(0.001);
    expect(q.params.randPointCount).toBe(100_000);
    expect([q.params.minX, q.params.maxX]).toEqual([100, 900]);
    expect(q.params.velThresh).toBe(3);
    expect(q.problems.join("\n")).toMatch(
      /n="abc" is not a number; using 5 \(allowed: a whole number from 1 to 10000\)/,
    );
    expect(q.problems.join("\n")).toMatch(/T="-1" is out of range; using 0.001/);
    expect(q.problems.join("\n")).toMatch(/x0=900 is above x1=100; swapped them/);
    expect(q.problems.join("\n")).toMatch(/v="2.6" is not a whole number; using 3/);
    expect(q.problems.join("\n")).toMatch(/unknown key "zzz" ignored/);
  });

  it("treats a missing or empty seed as absent, and cuts long ones", () => {
    expect(parseQuery("").seed).toBeNull();
    expect(parseQuery("seed=").seed).toBeNull();
    expect(parseQuery("seed=").problems).toEqual(["seed is empty; using a new random seed"]);
    const long = parseQuery(`seed=${"x".repeat(10_000)}`);
    expect(long.seed).toBe("x".repeat(64));
    expect(long.problems[0]).toMatch(/longer than 64 characters/);
    expect(parseQuery(`seed=${"😀".repeat(70)}`).seed).toBe("😀".repeat(64));
  });

  it("reports unknown format versions and duplicate keys", () => {
    expect(parseQuery("seed=a&fv=2").problems[0]).toMatch(/format version fv="2" is not one this release knows/);
    const dup = parseQuery("seed=a&n=3&n=4");
    expect(dup.params.viaPointCount).toBe(3);
    expect(dup.problems).toEqual(['"n" is given more than once; using the first']);
  });

  it("always yields a valid state from any query string", () => {
    const keys = fc.constantFrom("seed", "n", "r", "T", "x0", "x1", "y0", "y1", "v", "a", "fv", "<b>", "");
    const junk = fc.oneof(
      fc.string({ maxLength: 30 }),
      fc.constantFrom(
        "",
        "NaN",
        "Infinity",
        "-Infinity",
        "1e308",
        "-0",
        "0x10",
        "  7 ",
        "5e-400",
        "<script>alert(1)</script>",
        "%00",
        "１２",
      ),
      fc.double().map(String),
      fc.integer().map(String),
    );
    const query = fc
      .array(fc.tuple(keys, junk), { maxLength: 20 })
      .map((pairs) => pairs.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join("&"));
    fc.assert(
      fc.property(
        fc.oneof(query, fc.string({ maxLength: 200 }), fc.string({ unit: "binary", maxLength: 100 })),
        (q) => {
          const parsed = parseQuery(q);
          expect(() => resolveParams(parsed.params)).not.toThrow();
          if (parsed.seed !== null) expect([...parsed.seed].length).toBeLessThanOrEqual(64);
          for (const problem of parsed.problems) expect(problem.length).toBeLessThan(300);
          const round = parseQuery(toQuery(parsed.params, parsed.seed ?? "s"));
          expect(round.params).toEqual(parsed.params);
        },
      ),
      { numRuns: 1000 },
    );
    // and the state generates a contour with no NaN
    const parsed = parseQuery("seed=x&n=abc&T=-1&v=1e999&a=-5");
    const g = generate({ ...parsed.params, viaPointCount: 3 }, parsed.seed ?? "s");
    expect(Number.isFinite(g.contour.length)).toBe(true);
  });

  it("never throws, whatever it is given, and refuses to write a link without a seed", () => {
    for (const junk of [undefined, null, 5, {}, []]) expect(parseQuery(junk as never).params).toEqual(DEFAULT_PARAMS);
    expect(() => toQuery({}, "")).toThrow(/seed must be 1 to 64 characters long, got 0/);
    expect(() => toQuery({}, undefined as never)).toThrow(TypeError);
  });

  it("caps the list of problems", () => {
    const q = parseQuery(Array.from({ length: 200 }, (_, k) => `junk${k}=1`).join("&"));
    expect(q.problems.length).toBeLessThanOrEqual(12);
    expect(q.problems.at(-1)).toMatch(/and \d+ more problems/);
  });
});

describe("correctParam", () => {
  it("keeps valid values and corrects the rest to the nearest allowed", () => {
    expect(correctParam("viaPointCount", 12)).toEqual({ value: 12 });
    expect(correctParam("viaPointCount", "12")).toEqual({ value: 12 });
    expect(correctParam("viaPointCount", 0)).toMatchObject({
      value: 1,
      problem: expect.stringMatching(/n=.0. is out of range; using 1/),
    });
    expect(correctParam("stepSize", NaN)).toMatchObject({ value: 10 });
    expect(correctParam("accThresh", "lots")).toMatchObject({
      value: 100,
      problem: expect.stringMatching(/not a number/),
    });
    expect(correctParam("minX", {})).toMatchObject({ value: 0 });
    expect(() => correctParam("zz" as never, 1)).toThrow(/^unknown parameter zz \(parameters: viaPointCount, /);
    expect(() => correctParam("n" as never, 1)).toThrow(
      "unknown parameter n; did you mean viaPointCount (n in a link)?",
    );
    expect(() => correctParam(7 as never, 1)).toThrow(TypeError);
  });
});
