// The package's version, from its package.json, two folders up both when built (lib/cli/version.js,
// one file a module) and under tsx (src/cli/version.ts).

import { readFileSync } from "node:fs";

// In a variable: Vite would inline a literal `new URL("…", import.meta.url)` as an asset.
const PACKAGE_JSON = "../../package.json";

export function packageVersion(): string {
  const text = readFileSync(new URL(PACKAGE_JSON, import.meta.url), "utf8");
  return (JSON.parse(text) as { version: string }).version;
}
