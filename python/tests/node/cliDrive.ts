// The JavaScript command's `generate` for many argument lists in one process, for
// python/tests/test_cli_drive.py (live, not a fixture file): runGenerate as src/cli/main.ts calls
// it, its stdout's bytes collected, a UsageError as main.ts reports it ("quintic-loops: …" on
// stderr, exit status 2), any other error as status 1. One Node start instead of one a case.
//   npx tsx python/tests/node/cliDrive.ts cases.json out.jsonl
// cases.json: an array of argument lists (after "generate"); out.jsonl: one record a case,
// { stdout (base64), stderr, status }.

import { readFileSync, writeFileSync } from "node:fs";
import { Writable } from "node:stream";
import { EXIT, UsageError } from "../../../src/cli/errors.ts";
import { runGenerate } from "../../../src/cli/generate.ts";

const [casesPath, outPath] = process.argv.slice(2);
const cases = JSON.parse(readFileSync(casesPath, "utf8")) as string[][];
const lines: string[] = [];
for (const args of cases) {
  const chunks: Buffer[] = [];
  const stdout = new Writable({
    write(chunk: Buffer | string, _encoding, done) {
      chunks.push(typeof chunk === "string" ? Buffer.from(chunk, "utf8") : Buffer.from(chunk));
      done();
    },
  });
  let status: number;
  let stderr = "";
  try {
    status = runGenerate(args, stdout);
  } catch (error) {
    if (error instanceof UsageError) {
      stderr = `quintic-loops: ${error.message}\n`;
      status = EXIT.usage;
    } else {
      stderr = `quintic-loops: ${error instanceof Error ? error.message : String(error)}\n`;
      status = EXIT.failure;
    }
  }
  lines.push(JSON.stringify({ stdout: Buffer.concat(chunks).toString("base64"), stderr, status }));
}
writeFileSync(outPath, `${lines.join("\n")}\n`);
