// The tracing point's clock: where it is on the lap, how fast it goes, whether it moves. The
// app and the widget drive it from requestAnimationFrame (tick); a recorder frame by frame
// (step). A lap takes LAP_SECONDS / speed whatever the contour, so a new contour keeps the
// point's phase of the lap, not its t.

import type { Contour, SpeedProfile } from "../../core/index.ts";
import { SPEED_RANGE, advanceTime, wrapTime, type Pacing } from "./pacing.ts";

/** The longest step one frame may take (s): a slow frame or a stalled tab must not make the point jump. */
export const MAX_FRAME_STEP = 0.1;

export class Playback {
  /** Laps per LAP_SECONDS. */
  speed: number = SPEED_RANGE.default;
  pacing: Pacing = "time";
  /** The retimed lap that "retimed" pacing follows (of the contour shown); null: paced as "time". */
  profile: SpeedProfile | null = null;
  private time = 0;
  private moving: boolean;
  /** requestAnimationFrame time of the last tick while playing; null: the next tick only starts the clock. */
  private lastNow: number | null = null;
  private current: Contour | null = null;

  constructor(playing = false) {
    this.moving = playing;
  }

  /** Global time of the tracing point, in [0, period); 0 until there is a contour. */
  get t(): number {
    return this.time;
  }

  get playing(): boolean {
    return this.moving;
  }

  get contour(): Contour | null {
    return this.current;
  }

  /** A frame at requestAnimationFrame time `now` (ms): advances by the real time since the last one, at most MAX_FRAME_STEP. */
  tick(now: number): number {
    if (!this.moving) {
      this.lastNow = null;
      return this.time;
    }
    const dt = this.lastNow === null ? 0 : Math.min(MAX_FRAME_STEP, Math.max(0, (now - this.lastNow) / 1000));
    this.lastNow = now;
    return this.step(dt);
  }

  /** Advances exactly `dt` seconds of playback, playing or not (a video frame: step(1 / fps)). */
  step(dt: number): number {
    if (this.current !== null) {
      this.time = advanceTime(this.current, this.time, dt, this.speed, this.pacing, this.profile);
    }
    return this.time;
  }

  /** A new contour under the point, at the same phase of the lap (the first one: at t = 0). */
  rebase(contour: Contour): void {
    const old = this.current;
    const phase = old !== null && old.period > 0 ? this.time / old.period : 0;
    this.current = contour;
    this.time = wrapTime(phase * contour.period, contour.period);
  }

  /** Puts the point at `t` (any real: taken modulo the lap). */
  seek(t: number): void {
    this.time = this.current === null ? 0 : wrapTime(t, this.current.period);
  }

  play(): void {
    this.setPlaying(true);
  }

  pause(): void {
    this.setPlaying(false);
  }

  /** Returns whether it now plays. */
  toggle(): boolean {
    this.setPlaying(!this.moving);
    return this.moving;
  }

  /** Starting or stopping restarts the clock: the first frame after it does not move the point. */
  setPlaying(playing: boolean): void {
    if (playing === this.moving) return;
    this.moving = playing;
    this.lastNow = null;
  }

  /** Frames stopped for a while (off screen, hidden tab): the next tick resumes without a jump. */
  resetClock(): void {
    this.lastNow = null;
  }
}
