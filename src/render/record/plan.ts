// What a recording is: its size, frame rate and format, and the frames that make one lap.
// Plain data and pure functions; the app's panel, the widget's Record button, the recorder and the
// tests share them.

import { LAP_SECONDS } from "../time/pacing.ts";
import type { Viewport } from "../scene/view.ts";

export type RecordSize = "view" | "720p" | "1080p" | "square";
export type RecordFps = 30 | 60;
export type RecordFormat = "webm" | "mp4" | "gif";

export const RECORD_SIZES: Readonly<Record<string, RecordSize>> = {
  "the view": "view",
  "720p (1280 × 720)": "720p",
  "1080p (1920 × 1080)": "1080p",
  "square (1080 × 1080)": "square",
};

export const RECORD_FPS: Readonly<Record<string, RecordFps>> = { "30 fps": 30, "60 fps": 60 };

export const FORMAT_LABELS: Readonly<Record<RecordFormat, string>> = {
  webm: "Record WebM",
  mp4: "Record MP4",
  gif: "Record GIF",
};

/** A GIF's longest side at most (px): its frames are not compressed across time, so it grows fast. */
export const GIF_MAX_SIDE = 640;
/** A GIF's frames at most: a slow lap gets fewer frames per second instead. */
export const GIF_MAX_FRAMES = 600;
/** Delays are whole hundredths of a second and browsers slow anything under 2 to 10: 30 fps at most. */
export const GIF_MAX_FPS = 30;

const PRESETS: Readonly<Record<Exclude<RecordSize, "view">, { width: number; height: number }>> = {
  "720p": { width: 1280, height: 720 },
  "1080p": { width: 1920, height: 1080 },
  square: { width: 1080, height: 1080 },
};

/** The seconds one lap takes on screen at `speed` (laps per LAP_SECONDS). */
export function lapSeconds(speed: number): number {
  return LAP_SECONDS / speed;
}

/** Down to an even number, at least 2: 4:2:0 video needs even sides. */
const even = (px: number) => Math.max(2, 2 * Math.floor(px / 2));

/**
 * The off-screen viewport of a recording. Presets are drawn as if on a 720-pixel-high screen
 * scaled up (lines and labels keep their proportions); the view at the screen's own pixels.
 * A GIF is scaled down to GIF_MAX_SIDE. Sides are even.
 */
export function recordViewport(size: RecordSize, screen: Viewport, format: RecordFormat): Viewport {
  let width: number, height: number, dpr: number;
  if (size === "view") {
    dpr = screen.dpr;
    width = screen.width * dpr;
    height = screen.height * dpr;
  } else {
    ({ width, height } = PRESETS[size]);
    dpr = Math.max(1, Math.min(width, height) / 720);
  }
  if (format === "gif" && Math.max(width, height) > GIF_MAX_SIDE) {
    const shrink = GIF_MAX_SIDE / Math.max(width, height);
    width *= shrink;
    height *= shrink;
    dpr *= shrink;
  }
  width = even(Math.round(width));
  height = even(Math.round(height));
  return { width: width / dpr, height: height / dpr, dpr };
}

export interface FramePlan {
  /** Frames in the file: one lap, the frame that would repeat the first left out. */
  count: number;
  /** The lap's duration in the file (s): count frames of `frameSeconds`. */
  seconds: number;
  frameSeconds: number;
  fps: number;
}

/** The frames of one lap of `seconds` at `fps` (a GIF: within its rate and frame caps). */
export function framePlan(seconds: number, fps: RecordFps, format: RecordFormat): FramePlan {
  let rate: number = fps;
  if (format === "gif") rate = Math.min(rate, GIF_MAX_FPS, GIF_MAX_FRAMES / seconds);
  const count = Math.max(2, Math.round(seconds * rate));
  return { count, seconds, frameSeconds: seconds / count, fps: count / seconds };
}

/** Frame k's start in whole microseconds (what WebCodecs and the muxers count in). */
export function frameTimestamp(plan: FramePlan, k: number): number {
  return Math.round((k * plan.seconds * 1e6) / plan.count);
}

/**
 * Frame k's GIF delay (ms, a multiple of 10): the hundredths are rounded on the running total,
 * so the lap keeps its length however the frame time divides.
 */
export function gifDelay(plan: FramePlan, k: number): number {
  const at = (i: number) => Math.round((i * plan.seconds * 100) / plan.count);
  return 10 * Math.max(1, at(k + 1) - at(k));
}

export const EXTENSIONS: Readonly<Record<RecordFormat, string>> = { webm: "webm", mp4: "mp4", gif: "gif" };
