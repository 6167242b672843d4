import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { generate, toJSON } from "../../../src/core/index.ts";
import { GOLDEN_CASES } from "../../golden/cases.ts";

const golden = JSON.parse(readFileSync(new URL("../../golden/v1.json", import.meta.url), "utf8")) as {
  formatVersion: number;
  cases: { seed: string; params: object; json: unknown }[];
};

describe("format v1 freeze", () => {
  it("covers every golden case", () => {
    expect(golden.formatVersion).toBe(1);
    expect(golden.cases.map(({ seed, params }) => ({ seed, params }))).toEqual(GOLDEN_CASES);
  });

  it.each(golden.cases.map((c, k) => [k, c] as const))(
    "case %i reproduces its JSON export to the byte",
    (_, { seed, params, json }) => {
      expect(toJSON(generate(params, seed))).toBe(`${JSON.stringify(json, null, 2)}\n`);
    },
  );
});
