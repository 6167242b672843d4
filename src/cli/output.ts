// Output that appears whole or not at all: everything is written to a temporary file (or
// directory) beside the target, renamed onto it on success and removed on failure or Ctrl+C.
// Opening the temporary file is the check that --out is writable, made before any work.

import {
  closeSync,
  existsSync,
  mkdirSync,
  openSync,
  readdirSync,
  renameSync,
  rmdirSync,
  rmSync,
  statSync,
  writeSync,
} from "node:fs";
import { basename, dirname, join, resolve } from "node:path";
import { UsageError } from "./errors.ts";

/** Cleanups to run when the process is interrupted: each removes one temporary file or folder. */
const pending = new Set<() => void>();

/** Remove every temporary output not yet committed (on SIGINT, SIGTERM or a failure). */
export function abandonAll(): void {
  for (const cleanup of [...pending]) cleanup();
}

function tempName(path: string): string {
  return join(dirname(path), `.${basename(path)}.${process.pid}.tmp`);
}

function cannotWrite(path: string, error: unknown): UsageError {
  const code = (error as NodeJS.ErrnoException).code;
  const why = code === "ENOENT" ? "its folder does not exist" : (code ?? String(error));
  return new UsageError(`--out ${JSON.stringify(path)} cannot be written (${why})`);
}

/** A file written through a temporary one. */
export class AtomicFile {
  private fd: number | null;
  private readonly tmp: string;
  private readonly cleanup = () => this.abandon();

  /** @throws UsageError when `path` is a folder or cannot be created */
  constructor(readonly path: string) {
    if (existsSync(path) && statSync(path).isDirectory()) {
      throw new UsageError(`--out ${JSON.stringify(path)} is a folder (a file is wanted)`);
    }
    this.tmp = tempName(resolve(path));
    try {
      this.fd = openSync(this.tmp, "w", 0o666);
    } catch (error) {
      throw cannotWrite(path, error);
    }
    pending.add(this.cleanup);
  }

  write(text: string | Uint8Array): void {
    if (this.fd === null) throw new Error("write after close");
    if (typeof text === "string") writeSync(this.fd, text);
    else writeSync(this.fd, text);
  }

  /** Close the temporary file and rename it onto the target. */
  commit(): void {
    if (this.fd === null) return;
    closeSync(this.fd);
    this.fd = null;
    renameSync(this.tmp, this.path);
    pending.delete(this.cleanup);
  }

  /** Close and remove the temporary file; the target is untouched. */
  abandon(): void {
    if (this.fd !== null) {
      try {
        closeSync(this.fd);
      } catch {
        // already closed
      }
      this.fd = null;
    }
    rmSync(this.tmp, { force: true });
    pending.delete(this.cleanup);
  }
}

/** A folder filled through a temporary one; the target must be absent or empty. */
export class AtomicDir {
  readonly tmp: string;
  private open = true;
  private readonly cleanup = () => this.abandon();

  /** @throws UsageError when `path` is a file, a folder with files in it, or cannot be created */
  constructor(readonly path: string) {
    if (existsSync(path)) {
      if (!statSync(path).isDirectory()) {
        throw new UsageError(`--out ${JSON.stringify(path)} is a file (svg-dir wants a folder)`);
      }
      if (readdirSync(path).length > 0) {
        throw new UsageError(`--out ${JSON.stringify(path)} is a folder with files in it (give a new or empty one)`);
      }
    }
    this.tmp = tempName(resolve(path));
    try {
      rmSync(this.tmp, { recursive: true, force: true });
      mkdirSync(this.tmp);
    } catch (error) {
      throw cannotWrite(path, error);
    }
    pending.add(this.cleanup);
  }

  commit(): void {
    if (!this.open) return;
    this.open = false;
    if (existsSync(this.path)) rmdirSync(this.path); // empty: checked when opened
    renameSync(this.tmp, this.path);
    pending.delete(this.cleanup);
  }

  abandon(): void {
    this.open = false;
    rmSync(this.tmp, { recursive: true, force: true });
    pending.delete(this.cleanup);
  }
}
