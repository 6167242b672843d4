// Reading an exported JSON file back: the same state, to the byte of its toJSON, with edits or
// without; and for anything that is not an export, a sentence and nothing else, never a throw.

import { readFileSync } from "node:fs";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { drawViaPoints, fromJSON, generate, toJSON, type ParsedJSON, type ViaPoint } from "../../../src/core/index.ts";
import { GOLDEN_CASES } from "../../golden/cases.ts";
import { params, seed } from "../../support/arbitraries.ts";
import { modestViaPoint, viaPoint } from "../../support/viaArbitraries.ts";

const golden = JSON.parse(readFileSync(new URL("../../golden/v1.json", import.meta.url), "utf8")) as {
  cases: { json: unknown }[];
};

/** toJSON of what the file says, as the app would rebuild it. */
function again(text: string): string {
  const read = fromJSON(text);
  expect(read.problems).toEqual([]);
  return toJSON(generate(read.params!, read.seed!, read.viaPoints));
}

function refused(read: ParsedJSON, reason: RegExp): void {
  expect(read.params).toBeNull();
  expect(read.seed).toBeNull();
  expect(read.viaPoints).toBeNull();
  expect(read.problems).toHaveLength(1);
  expect(read.problems[0]).toMatch(reason);
}

const point = (x: number, y = 0, vx = 0, vy = 0, ax = 0, ay = 0): ViaPoint => ({ x, y, vx, vy, ax, ay });
const base = () => JSON.parse(toJSON(generate({ viaPointCount: 3 }, "base"))) as Record<string, unknown>;
const editedBase = () =>
  JSON.parse(toJSON(generate({}, "base", [point(0, 0, 10, 0, 0, 1), point(50, 40, 0, -5, 0, 0)]))) as Record<
    string,
    unknown
  >;
const text = (document: unknown) => JSON.stringify(document, null, 2);

describe("fromJSON(toJSON(x))", () => {
  it("gives every golden file's bytes again, read as the seed's draw", () => {
    for (const { json } of golden.cases) {
      const file = `${JSON.stringify(json, null, 2)}\n`;
      expect(fromJSON(file).viaPoints).toBeNull();
      expect(again(file)).toBe(file);
    }
    for (const { seed: s, params: p } of GOLDEN_CASES) expect(fromJSON(toJSON(generate(p, s))).seed).toBe(s);
  });

  it("gives an edited file's bytes again, its via points to the bit", () => {
    fc.assert(
      fc.property(
        params(4),
        seed,
        fc.array(fc.oneof(modestViaPoint, viaPoint), { minLength: 1, maxLength: 5 }),
        (p, s, via) => {
          const file = toJSON(generate(p, s, via));
          const read = fromJSON(file);
          expect(read.viaPoints).toHaveLength(via.length);
          expect(read.params!.viaPointCount).toBe(via.length);
          expect(again(file)).toBe(file);
        },
      ),
      { numRuns: 40 },
    );
  });

  it("keeps an edit of more than 1 000 via points, whose query is null, in the file alone", () => {
    const via = drawViaPoints({ viaPointCount: 1200 }, "many").map((q, i) =>
      i % 7 === 0 ? { ...q, vx: -0, x: q.x + 0.1 } : q,
    );
    const file = toJSON(generate({ randPointCount: 3 }, "many", via));
    expect(JSON.parse(file).query).toBeNull();
    expect(again(file)).toBe(file);
  });
});

describe("fromJSON against files that are not exports", () => {
  it("refuses what is not text, empty, too long or not JSON", () => {
    refused(fromJSON(5 as never), /^the file must be text, got 5$/);
    refused(fromJSON(null as never), /must be text/);
    refused(fromJSON(""), /^the file is empty$/);
    refused(fromJSON("   \n"), /empty/);
    // Refused by its length, before any parse: the message says which.
    refused(
      fromJSON("x".repeat(50 * 1024 * 1024)),
      /^the file is 52428800 characters long, more than the 33554432 read/,
    );
    refused(fromJSON("{"), /^the file is not JSON \(it does not parse\)$/);
    refused(fromJSON("junk"), /not JSON/);
    refused(fromJSON(`${toJSON(generate({}, "s")).slice(0, -20)}`), /not JSON/);
    refused(fromJSON("\u0000\u0001binary"), /not JSON/);
  });

  it("refuses deep nesting before parsing it", () => {
    const deep = `${"[".repeat(1_000_000)}${"]".repeat(1_000_000)}`;
    refused(fromJSON(deep), /^the file nests arrays or objects more than 8 deep; an export nests 4$/);
    const document = base();
    document.segments = [[[[[[[[[[1]]]]]]]]]];
    refused(fromJSON(text(document)), /nests .* more than 8 deep/);
    // Brackets inside strings are text, not nesting.
    expect(fromJSON(toJSON(generate({}, '[[[[[[[[[[[[[[[[[[[[\\"{{{{{{{{{{{{'))).problems).toEqual([]);
  });

  it("refuses __proto__ keys, wherever they are", () => {
    refused(fromJSON('{"__proto__": {"polluted": true}}'), /^the file holds a "__proto__" key, which no export has$/);
    const inParams = toJSON(generate({}, "s")).replace(
      '"params": {',
      '"params": { "__proto__": { "viaPointCount": 9 },',
    );
    refused(fromJSON(inParams), /"__proto__"/);
    const deep = toJSON(generate({}, "s")).replace('"randomPoints": [', '"randomPoints": [{ "\\u005f_proto__": 1 },');
    refused(fromJSON(deep), /"__proto__"/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    // A seed may be called __proto__: that is a value, not a key.
    expect(again(toJSON(generate({}, "__proto__")))).toBe(toJSON(generate({}, "__proto__")));
  });

  it("refuses another format or version, and fields missing or of the wrong kind", () => {
    const cases: [(d: Record<string, unknown>) => void, RegExp][] = [
      [
        (d) => (d.format = "svg"),
        /^the file is not a Quintic Loops export \(its format is "svg", not "quintic-loops"\)$/,
      ],
      [(d) => delete d.format, /its format is undefined/],
      [(d) => (d.formatVersion = 2), /^the file's formatVersion is 2; this release reads format 1$/],
      [(d) => (d.formatVersion = "1"), /formatVersion is "1"/],
      [(d) => delete d.formatVersion, /formatVersion is undefined/],
      [(d) => delete d.seed, /^seed must be text of 1 to 64 characters, got undefined$/],
      [(d) => (d.seed = 42), /^seed must be text .*, got 42$/],
      [(d) => (d.seed = ""), /^seed must be text/],
      [(d) => (d.seed = "a\ud800"), /half of a surrogate pair/],
      [(d) => delete d.params, /^params must be an object, got undefined$/],
      [(d) => (d.params = [1, 2]), /^params must be an object, got an array$/],
      [
        (d) => ((d.params as Record<string, unknown>).stepSize = "10"),
        /^params\.stepSize must be a number from 0\.001 to 10000, got "10"$/,
      ],
      [(d) => delete (d.params as Record<string, unknown>).maxY, /^params\.maxY must be .*, got nothing$/],
      [(d) => ((d.params as Record<string, unknown>).minX = null), /params\.minX .* got null/],
      [(d) => (d.edited = "yes"), /^edited must be true, false or absent, got "yes"$/],
      [(d) => (d.edited = 1), /^edited must be true/],
      [
        (d) => ((d.edited = true), delete d.viaPoints),
        /^viaPoints must be an array of 1 to 10000 via points, got undefined$/,
      ],
      [(d) => ((d.edited = true), (d.viaPoints = [])), /^viaPoints must hold 1 to 10000 via points, got 0$/],
      [(d) => ((d.edited = true), (d.viaPoints = Array(10_001).fill(point(0)))), /got 10001$/],
      [(d) => ((d.edited = true), (d.viaPoints = [null])), /^viaPoints\[0\] must be an object, got null$/],
      [
        (d) => ((d.edited = true), (d.viaPoints = [point(0), { ...point(1), ay: "2" }])),
        /^viaPoints\[1\]\.ay must be a number, got "2"$/,
      ],
      [(d) => ((d.edited = true), (d.viaPoints = [{ x: 1 }])), /^viaPoints\[0\]\.y must be a number, got undefined$/],
    ];
    for (const [change, reason] of cases) {
      const document = base();
      change(document);
      refused(fromJSON(text(document)), reason);
    }
    refused(fromJSON("[]"), /^the file must be an object, got an array$/);
    refused(fromJSON("null"), /^the file must be an object, got null$/);
    refused(fromJSON('"text"'), /must be an object, got "text"/);
  });

  it("corrects values out of range as a link's, one sentence each, the rest as it was", () => {
    const document = base();
    Object.assign(document.params as object, {
      stepSize: Infinity, // what JSON.parse makes of 1e999
      viaPointCount: 2.6,
      minX: 900,
      maxX: 100,
      accThresh: -5,
    });
    const read = fromJSON(text(document).replace('"stepSize": null', '"stepSize": 1e999'));
    expect(read.problems).toEqual([
      "params.viaPointCount=2.6 is not a whole number; using 3 (allowed: a whole number from 1 to 10000)",
      "params.stepSize=Infinity is out of range; using 10000 (allowed: a number from 0.001 to 10000)",
      "params.accThresh=-5 is out of range; using 0 (allowed: a whole number from 0 to 100000)",
      "params.minX=900 is above params.maxX=100; swapped them",
    ]);
    expect(read.params).toMatchObject({ viaPointCount: 3, stepSize: 10_000, minX: 100, maxX: 900, accThresh: 0 });
    expect(read.seed).toBe("base");

    const long = base();
    long.seed = "é".repeat(70);
    expect(fromJSON(text(long)).seed).toBe("é".repeat(64));
    expect(fromJSON(text(long)).problems).toEqual(["seed is longer than 64 characters; using its first 64"]);
  });

  it("clamps via values beyond ±1e6 and follows the via points' count, saying so", () => {
    const document = editedBase();
    (document.viaPoints as ViaPoint[])[1].vy = -2e6;
    (document.viaPoints as ViaPoint[])[0].x = 3e6;
    (document.params as Record<string, unknown>).viaPointCount = 7;
    const read = fromJSON(text(document).replace("-2000000", "-1e999"));
    expect(read.viaPoints![0].x).toBe(1e6);
    expect(read.viaPoints![1].vy).toBe(-1e6);
    expect(read.params!.viaPointCount).toBe(2);
    expect(read.problems).toEqual([
      "viaPoints[0].x=3000000 is out of range; using 1000000 (allowed: -1000000 to 1000000) (and 1 more values out of range, clamped alike)",
      "params.viaPointCount=7 disagrees with the 2 via points; using 2",
    ]);
    expect(() => generate(read.params!, read.seed!, read.viaPoints)).not.toThrow();
  });

  it("reads an unedited file's state from its params and seed, whatever its derived fields say", () => {
    const document = base();
    document.viaPoints = "not even an array";
    document.segments = null;
    document.query = "seed=other";
    const read = fromJSON(text(document));
    expect(read.problems).toEqual([]);
    expect(read.viaPoints).toBeNull();
    expect(toJSON(generate(read.params!, read.seed!, read.viaPoints))).toBe(
      toJSON(generate({ viaPointCount: 3 }, "base")),
    );
  });

  it("never throws, and gives a whole state or none, whatever is changed in a file", () => {
    const json = fc.letrec((tie) => ({
      value: fc.oneof(
        { depthSize: "small" },
        fc.constant(null),
        fc.boolean(),
        fc.double(),
        fc.string(),
        fc.array(tie("value"), { maxLength: 3 }),
        fc.dictionary(fc.string({ maxLength: 4 }), tie("value"), { maxKeys: 3 }),
      ),
    })).value;
    const keys = ["format", "formatVersion", "seed", "query", "edited", "params", "viaPoints", "segments", "__proto__"];
    fc.assert(
      fc.property(
        fc.boolean(),
        fc.constantFrom(...keys),
        json,
        fc.constantFrom(...["viaPointCount", "stepSize", "minX"]),
        (edited, key, value, param) => {
          const document = edited ? editedBase() : base();
          if (key === "params" && typeof value !== "object")
            (document.params as Record<string, unknown>)[param] = value;
          else document[key] = value;
          let read: ParsedJSON | undefined;
          expect(() => (read = fromJSON(text(document)))).not.toThrow();
          const r = read!;
          if (r.params === null) {
            expect(r.seed).toBeNull();
            expect(r.viaPoints).toBeNull();
            expect(r.problems).toHaveLength(1);
          } else {
            expect(typeof r.seed).toBe("string");
            expect(() => generate(r.params!, r.seed!, r.viaPoints)).not.toThrow();
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});
