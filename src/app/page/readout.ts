// The status line's readout: seed, n, where t is in the lap, its length, and "computing…" while
// a newer loop is generated off the page's thread (said only after 150 ms, so that a quick one
// does not flicker). Written at most every 100 ms while the loop plays.

import type { Contour } from "../../core/index.ts";

export interface ReadoutState {
  readonly seed: string;
  readonly contour: Contour;
  readonly t: number;
  /** The lap's own seconds (the trajectory table's duration, or n·T). */
  readonly lap: number;
  /** The retimed lap's seconds (the Drive limits), or null: none. */
  readonly driven?: number | null;
  readonly pending: boolean;
}

const COMPUTING_AFTER_MS = 150;
const EVERY_MS = 100;

const digits = (v: number) => (Math.abs(v) >= 1e6 ? v.toExponential(3) : v.toFixed(2));

export function readoutText({ seed, contour: c, t, lap, driven, pending }: ReadoutState): string {
  // The lap's own seconds only when they differ from n·T: the t readout already says n·T.
  const own = lap === c.period ? "" : ` · lap ${digits(lap)} s`;
  const computing = pending ? " · computing…" : "";
  const drive = driven === undefined || driven === null ? "" : ` · driven lap ${digits(driven)} s`;
  return `seed ${seed} · n = ${c.viaPointCount} · t = ${digits(t)} of ${digits(c.period)}${own} · L = ${digits(c.length)}${drive}${computing}`;
}

export class Readout {
  private computing: ReturnType<typeof setTimeout> | undefined;
  private last = -Infinity;

  constructor(
    private readonly el: HTMLElement,
    private readonly state: () => ReadoutState,
  ) {}

  update(): void {
    this.el.textContent = readoutText(this.state());
  }

  /** From an animation frame: writes when the last write is 100 ms old; says whether it did. */
  tick(now: number): boolean {
    if (now - this.last <= EVERY_MS) return false;
    this.last = now;
    this.update();
    return true;
  }

  /** The next tick writes, however recent the last write (a new loop is shown). */
  invalidate(): void {
    this.last = -Infinity;
  }

  /** A loop is being generated elsewhere: say so if it takes a while. */
  computingSoon(): void {
    clearTimeout(this.computing);
    this.computing = setTimeout(() => this.update(), COMPUTING_AFTER_MS);
  }

  /** The loop asked for is in. */
  arrived(): void {
    clearTimeout(this.computing);
    this.update();
  }

  dispose(): void {
    clearTimeout(this.computing);
  }
}
