// How often a large loop's morph may show a new frame. A new frame is a new loop: its curve and
// marks are drawn afresh, which in a software rasterizer can take several display frames. Shown
// at every animation frame, those would be all the page does (10 frames a second, the tracing
// point stuttering); so after each one the pace counts how long it took (the gap to the next
// animation frame) and lets enough cheap frames pass (cached layers: a couple of ms each) that
// the page keeps more than 30 frames a second on average, whatever the machine. Fewer morph
// frames, never a run of slow ones.

/** The average frame interval kept (ms): 36 frames a second, a margin over 30. */
const TARGET_MS = 1000 / 36;
/** Gaps shorter than this are not the display's frame interval (two callbacks in one frame). */
const SHORTEST_FRAME_MS = 4;

export class FramePace {
  private last: number | null = null;
  /** The display's frame interval: the shortest gap seen (16.7 ms at 60 Hz). */
  private refresh = 1000 / 60;
  /** Cheap frames still to pass before the next new frame. */
  private owed = 0;
  private heavy = false;

  /** An animation frame at `now` (ms): returns whether a new morph frame may be shown in it. */
  tick(now: number): boolean {
    if (this.last !== null) {
      const gap = now - this.last;
      if (gap >= SHORTEST_FRAME_MS) this.refresh = Math.min(this.refresh, gap);
      if (this.heavy) this.owed = framesOwed(gap, this.refresh);
      else if (this.owed > 0) this.owed--;
    }
    this.last = now;
    this.heavy = false;
    return this.owed === 0;
  }

  /** A new morph frame was shown in this animation frame. */
  shown(): void {
    this.heavy = true;
  }

  /** A new morph: its first frame may come at once. */
  reset(): void {
    this.last = null;
    this.owed = 0;
    this.heavy = false;
  }
}

/**
 * Cheap frames of `refresh` ms after one of `cost` ms so that their average interval is at most
 * TARGET_MS: m ≥ (cost − target) / (target − refresh).
 */
export function framesOwed(cost: number, refresh: number): number {
  if (refresh >= TARGET_MS) return 1; // a slow display: every other frame
  return Math.max(0, Math.ceil((cost - TARGET_MS) / (TARGET_MS - refresh)));
}
