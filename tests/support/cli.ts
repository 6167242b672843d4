// Running the built command line in tests: a build of src/ into a folder of its own (so that
// other tests may build lib/ meanwhile), and a promise-based spawn.

import { spawn, execFileSync, type ChildProcess } from "node:child_process";
import { copyFileSync, mkdirSync, rmSync } from "node:fs";
import { join, resolve } from "node:path";

export const ROOT = resolve(import.meta.dirname, "../..");

/**
 * Builds the package's JavaScript (no declarations) into node_modules/.cache/<name>/lib, with a
 * copy of package.json beside it (for --version).
 * @returns the path of cli.js
 */
export function buildCli(name: string): string {
  const base = join(ROOT, "node_modules/.cache", name);
  rmSync(base, { recursive: true, force: true });
  mkdirSync(base, { recursive: true });
  copyFileSync(join(ROOT, "package.json"), join(base, "package.json"));
  execFileSync(
    process.execPath,
    [
      join(ROOT, "node_modules/vite/bin/vite.js"),
      "build",
      "--config",
      "vite.lib.config.ts",
      "--outDir",
      join(base, "lib"),
      "--logLevel",
      "error",
    ],
    {
      cwd: ROOT,
      env: { ...process.env, QUINTIC_LIB_QUICK: "1" },
      stdio: ["ignore", "ignore", "inherit"],
      timeout: 120_000,
    },
  );
  return join(base, "lib/cli.js");
}

export interface Run {
  status: number | null;
  signal: NodeJS.Signals | null;
  stdout: string;
  stderr: string;
}

/** Runs `node cli args…`; `started` sees the child as soon as it is spawned. */
export function run(
  cli: string,
  args: readonly string[],
  options: { cwd?: string; started?: (child: ChildProcess) => void; timeoutMs?: number } = {},
): Promise<Run> {
  return new Promise((done, fail) => {
    const child = spawn(process.execPath, [cli, ...args], {
      cwd: options.cwd,
      stdio: ["ignore", "pipe", "pipe"],
      timeout: options.timeoutMs ?? 60_000,
    });
    let stdout = "";
    let stderr = "";
    child.stdout.setEncoding("utf8").on("data", (chunk: string) => (stdout += chunk));
    child.stderr.setEncoding("utf8").on("data", (chunk: string) => (stderr += chunk));
    child.on("error", fail);
    child.on("close", (status, signal) => done({ status, signal, stdout, stderr }));
    options.started?.(child);
  });
}
