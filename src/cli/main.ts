#!/usr/bin/env node
// The `quintic-loops` command: `generate` one loop or `batch` many. Bad input is one line on
// stderr and exit status 2, before anything is written; Ctrl+C removes any temporary output.

import { runBatch } from "./batch.ts";
import { EXIT, UsageError } from "./errors.ts";
import { runGenerate } from "./generate.ts";
import { MAIN_HELP } from "./help.ts";
import { abandonAll } from "./output.ts";
import { terminateAll } from "./pool.ts";
import { lineStart } from "./progress.ts";
import { packageVersion } from "./version.ts";

const NAME = "quintic-loops";

function onSignal(signal: NodeJS.Signals): void {
  terminateAll();
  abandonAll();
  // Over a progress line on a terminal (its width: the longest one, 80 columns); else plain text.
  process.stderr.write(`${lineStart(process.stderr, 80)}${NAME}: interrupted (${signal}); nothing written\n`);
  process.exit(signal === "SIGINT" ? EXIT.interrupted : 128 + 15);
}

export async function main(argv: readonly string[]): Promise<number> {
  const [command, ...rest] = argv;
  switch (command) {
    case "generate":
      return runGenerate(rest);
    case "batch":
      return runBatch(rest);
    case "help":
      if (rest[0] === "generate" || rest[0] === "batch") return main([rest[0], "--help"]);
      process.stdout.write(MAIN_HELP);
      return EXIT.ok;
    case "--help":
    case "-h":
      process.stdout.write(MAIN_HELP);
      return EXIT.ok;
    case "--version":
    case "-V":
      process.stdout.write(`${packageVersion()}\n`);
      return EXIT.ok;
    case undefined:
      process.stderr.write(MAIN_HELP);
      return EXIT.usage;
    default:
      throw new UsageError(`unknown command ${JSON.stringify(command)} (commands: generate, batch; see --help)`);
  }
}

process.on("SIGINT", onSignal);
process.on("SIGTERM", onSignal);
// A closed pipe (`… | head`) ends the command quietly.
process.stdout.on("error", (error: NodeJS.ErrnoException) => {
  if (error.code === "EPIPE") {
    abandonAll();
    process.exit(EXIT.ok);
  }
});

main(process.argv.slice(2)).then(
  (status) => {
    process.exitCode = status;
  },
  (error: unknown) => {
    terminateAll();
    abandonAll();
    if (error instanceof UsageError) {
      process.stderr.write(`${NAME}: ${error.message}\n`);
      process.exitCode = EXIT.usage;
    } else {
      process.stderr.write(`${NAME}: ${error instanceof Error ? error.message : String(error)}\n`);
      process.exitCode = EXIT.failure;
    }
  },
);
