// Rewrites tests/golden/v1.json. Run only for a deliberate new format (see SPEC.md): v1 output
// must never change, and golden.test.ts fails when it does.
import { writeFileSync } from "node:fs";
import { generate, toJSON } from "../../src/core/index.ts";
import { GOLDEN_CASES } from "./cases.ts";

const cases = GOLDEN_CASES.map(({ seed, params }) => ({
  seed,
  params,
  json: JSON.parse(toJSON(generate(params, seed))),
}));
writeFileSync(new URL("./v1.json", import.meta.url), `${JSON.stringify({ formatVersion: 1, cases }, null, 1)}\n`);
console.log(`wrote ${cases.length} golden cases`);
