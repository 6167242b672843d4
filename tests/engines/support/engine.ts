// One browser engine as the engine comparison needs it: open a page, evaluate an expression in
// it (a Promise's value is awaited), close. Each engine has its own driver module beside this one.

import { accessSync, constants } from "node:fs";

export interface Engine {
  /** "chromium", "firefox" or "webkit". */
  readonly name: string;
  /** The browser's own name and version, for the results. */
  readonly version: string;
  /** Loads `url` and waits for its load event. */
  open(url: string): Promise<void>;
  /** The value of a JavaScript expression in the page (JSON-serialisable; a Promise is awaited). */
  evaluate<T>(expression: string): Promise<T>;
  close(): Promise<void>;
}

export type EngineName = "chromium" | "firefox" | "webkit";

export const ENGINE_NAMES: readonly EngineName[] = ["chromium", "firefox", "webkit"];

/** A time limit for one step, naming what did not finish. */
export function within<T>(ms: number, what: string, work: Promise<T>): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  const late = new Promise<never>((_, fail) => {
    timer = setTimeout(() => fail(new Error(`${what} took more than ${ms} ms`)), ms);
  });
  return Promise.race([work, late]).finally(() => clearTimeout(timer));
}

/** Fails with the install command when a browser's executable is missing. */
export function requireExecutable(path: string, aptPackage: string): void {
  try {
    accessSync(path, constants.X_OK);
  } catch {
    throw new Error(`${path} is missing: apt-get install -y ${aptPackage} (.ci/run installs it)`);
  }
}
