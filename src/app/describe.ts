// The canvas's text alternative: what a screen reader user is told about the loop on screen (a
// visually hidden description the canvas points at), and a polite announcement when the loop
// becomes another one. Both follow the loop once a change settles, never per frame or per
// pointer move of a drag.

import type { Generated } from "../core/index.ts";

const SETTLE_MS = 300;

function figure(v: number): string {
  if (!Number.isFinite(v)) return String(v);
  return Math.abs(v) >= 1e6 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(2) : String(Number(v.toFixed(1)));
}

/** One paragraph on the loop: its seed, size, extent and random points. */
export function describeLoop(generated: Generated): string {
  const { contour, seed, randomPoints, edited } = generated;
  const b = contour.bounds;
  const n = contour.viaPointCount;
  const points = randomPoints.length;
  return [
    `A closed quintic loop from seed “${seed}”${edited ? ", with via points edited by hand" : ""}:`,
    `${n} via point${n === 1 ? "" : "s"}, length ${figure(contour.length)},`,
    `spanning x from ${figure(b.minX)} to ${figure(b.maxX)} and y from ${figure(b.minY)} to ${figure(b.maxY)},`,
    `with ${points} random point${points === 1 ? "" : "s"} spread evenly along its length.`,
  ].join(" ");
}

export class LoopDescription {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private announced: string | null = null;

  constructor(
    private readonly description: HTMLElement,
    private readonly live: HTMLElement,
  ) {}

  /** The loop shown now; the first call describes it without announcing it. */
  update(generated: Generated): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.timer = null;
      const text = describeLoop(generated);
      if (text === this.description.textContent) return;
      this.description.textContent = text;
      const key = `${generated.seed}\u0000${generated.contour.viaPointCount}`;
      if (this.announced !== null && key !== this.announced) this.live.textContent = `New loop. ${text}`;
      this.announced = key;
    }, SETTLE_MS);
  }

  dispose(): void {
    if (this.timer !== null) clearTimeout(this.timer);
  }
}
