// The batch's progress: one stderr line updated in place (done/total, rate, ETA), only when
// stderr is a terminal; files and pipes get only the summary line at the end, and no escape code
// ever. Under NO_COLOR (no-color.org) or TERM=dumb the line is redrawn with "\r" and spaces alone.

const REFRESH_MS = 100;
/** The terminal's "erase line", after a carriage return. */
const ERASE_LINE = "\r\x1b[2K";

/** Whether `stream` is a terminal that takes escape codes (not NO_COLOR, not TERM=dumb). */
export function takesEscapes(stream: { isTTY?: boolean }, env: NodeJS.ProcessEnv = process.env): boolean {
  return stream.isTTY === true && (env.NO_COLOR ?? "") === "" && env.TERM !== "dumb";
}

/**
 * What returns to the start of a live line and clears `width` characters of it: the erase-line
 * escape on a terminal that takes it, else spaces; nothing at all when `stream` is no terminal.
 */
export function lineStart(stream: { isTTY?: boolean }, width: number, env: NodeJS.ProcessEnv = process.env): string {
  if (stream.isTTY !== true) return "";
  if (takesEscapes(stream, env)) return ERASE_LINE;
  return width > 0 ? `\r${" ".repeat(width)}\r` : "\r";
}

export function duration(seconds: number): string {
  if (!Number.isFinite(seconds)) return "?";
  if (seconds < 60) return `${seconds.toFixed(seconds < 10 ? 1 : 0)} s`;
  const m = Math.floor(seconds / 60);
  const s = Math.round(seconds - 60 * m);
  return m < 60 ? `${m} min ${s} s` : `${Math.floor(m / 60)} h ${m % 60} min`;
}

const thousands = (n: number) => Math.round(n).toLocaleString("en-US");

export class Progress {
  private readonly started = performance.now();
  private shown = 0;
  /** Characters of the live line on screen (0: none). */
  private drawn = 0;

  constructor(
    private readonly total: number,
    private readonly stream: NodeJS.WriteStream = process.stderr,
    private readonly live = stream.isTTY === true,
    private readonly env: NodeJS.ProcessEnv = process.env,
  ) {}

  /** Seconds since the start. */
  elapsed(): number {
    return (performance.now() - this.started) / 1000;
  }

  update(done: number): void {
    if (!this.live) return;
    const now = performance.now();
    if (done < this.total && now - this.shown < REFRESH_MS) return;
    this.shown = now;
    const seconds = this.elapsed();
    const rate = seconds > 0 ? done / seconds : 0;
    const eta = rate > 0 ? (this.total - done) / rate : Number.POSITIVE_INFINITY;
    const percent = ((100 * done) / this.total).toFixed(0).padStart(3);
    const line = `${thousands(done)}/${thousands(this.total)} loops ${percent}%  ${thousands(rate)}/s  ETA ${duration(eta)}`;
    this.stream.write(`${lineStart(this.stream, this.drawn, this.env)}${line}`);
    this.drawn = line.length;
  }

  /** Clear the live line (before a summary or an error). */
  clear(): void {
    if (this.drawn > 0) this.stream.write(lineStart(this.stream, this.drawn, this.env));
    this.drawn = 0;
  }
}

/** The summary line: what was written, where, how fast. */
export function summary(count: number, where: string, seconds: number, jobs: number): string {
  const rate = seconds > 0 ? count / seconds : 0;
  const threads = `${jobs} worker${jobs === 1 ? "" : "s"}`;
  return `wrote ${thousands(count)} loops to ${where} in ${duration(seconds)} (${thousands(rate)} loops/s, ${threads})`;
}
