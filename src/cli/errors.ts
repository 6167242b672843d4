// Exit statuses, and the error that means "the command line is wrong": one line, status 2.

/** 0: done; 1: failed while working (I/O); 2: bad command line, nothing done; 130: interrupted. */
export const EXIT = { ok: 0, failure: 1, usage: 2, interrupted: 130 } as const;

/** A bad flag, value or --out: reported as one line, exit status 2, before any work. */
export class UsageError extends Error {
  override readonly name = "UsageError";
}

/** A value as a message quotes it: bare when it is plain, else as a JSON string. */
export function quote(value: string): string {
  if (value.length > 60) return JSON.stringify(`${value.slice(0, 60)}…`);
  return /^[\w.+-]+$/.test(value) ? value : JSON.stringify(value);
}
