// Where every benchmark leaves its figures: bench/results/<name>.json, pretty-printed, one file
// per benchmark, committed with the change it measures.

import { mkdirSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";

const RESULTS = resolve(import.meta.dirname, "results");

export function writeResults(name: string, report: unknown): void {
  mkdirSync(RESULTS, { recursive: true });
  writeFileSync(join(RESULTS, `${name}.json`), `${JSON.stringify(report, null, 2)}\n`);
}
