// The batch's progress: one stderr line updated in place (done/total, rate, ETA), only when
// stderr is a terminal; files and pipes get only the summary line at the end.

const REFRESH_MS = 100;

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
  private drawn = false;

  constructor(
    private readonly total: number,
    private readonly stream: NodeJS.WriteStream = process.stderr,
    private readonly live = stream.isTTY === true,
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
    this.stream.write(`\r\x1b[2K${line}`);
    this.drawn = true;
  }

  /** Clear the live line (before a summary or an error). */
  clear(): void {
    if (this.drawn) this.stream.write("\r\x1b[2K");
    this.drawn = false;
  }
}

/** The summary line: what was written, where, how fast. */
export function summary(count: number, where: string, seconds: number, jobs: number): string {
  const rate = seconds > 0 ? count / seconds : 0;
  const threads = `${jobs} worker${jobs === 1 ? "" : "s"}`;
  return `wrote ${thousands(count)} loops to ${where} in ${duration(seconds)} (${thousands(rate)} loops/s, ${threads})`;
}
