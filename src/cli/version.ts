// The package's version, from its package.json: lib/../ when built, src/cli/../../ under tsx.

import { readFileSync } from "node:fs";

export function packageVersion(): string {
  const where = import.meta.url.endsWith(".ts") ? "../../package.json" : "../package.json";
  const text = readFileSync(new URL(where, import.meta.url), "utf8");
  return (JSON.parse(text) as { version: string }).version;
}
