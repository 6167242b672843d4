// What the browser tests and the render benchmark may ask of a running app: where things are,
// what state it is in, and how long frames take. It reads, or changes things only through the
// same paths the panel uses; nothing here is needed to use the app.

import { toJSON, type ViaPoint } from "../core/index.ts";
import { advanceTime, handleTips, worldToScreen, type Playback, type Scene } from "../render/index.ts";
import type { EditMode } from "./edit/editMode.ts";
import type { Stage } from "./stage/stage.ts";
import type { ViewSettings } from "./store/viewSettings.ts";
import type { DocumentStore } from "./store/index.ts";
import type { Settings } from "./store/settings.ts";

export interface AppSnapshot {
  t: number;
  playing: boolean;
  frames: number;
  seed: string;
  period: number;
  /** A newer document's loop is being generated in the worker (the loop drawn is the previous one). */
  pending: boolean;
  /** A morph is under way, and how many morph frames have been shown since the page opened. */
  morphing: boolean;
  morphFrames: number;
  canvas: { width: number; height: number; cssWidth: number; cssHeight: number; dpr: number };
}

export interface ProbeHost {
  readonly store: DocumentStore;
  readonly settings: Settings<ViewSettings>;
  readonly playback: Playback;
  readonly stage: Stage;
  readonly edit: EditMode;
  /** The canvas that takes input (on top of the others, the same size). */
  readonly canvas: HTMLCanvasElement;
  scene(): Scene;
  /** Whether a newer document's loop is being generated. */
  pending(): boolean;
  readonly morphs: { readonly running: boolean; readonly frames: number };
  renderNow(): void;
  togglePlay(): void;
  requestDraw(): void;
}

type Point = { x: number; y: number };

export class Probe {
  constructor(private readonly host: ProbeHost) {}

  snapshot(): AppSnapshot {
    const { stage, playback, store } = this.host;
    const vp = stage.getViewport();
    const canvas = stage.painter.canvases()[0];
    return {
      t: playback.t,
      playing: playback.playing,
      frames: stage.frames,
      seed: store.document.seed,
      period: this.host.scene().contour.period,
      pending: this.host.pending(),
      morphing: this.host.morphs.running,
      morphFrames: this.host.morphs.frames,
      canvas: { width: canvas.width, height: canvas.height, cssWidth: vp.width, cssHeight: vp.height, dpr: vp.dpr },
    };
  }

  /** The view: the world point at the canvas's centre and CSS px per world unit. */
  view(): { cx: number; cy: number; scale: number } {
    const { cx, cy, scale } = this.host.stage.getView();
    return { cx, cy, scale };
  }

  /** Edit mode's handle scales (world units of arrow per unit of v and of a), or null outside it. */
  handleScales(): { velocityScale: number; accelerationScale: number } | null {
    const overlay = this.host.edit.overlay();
    return overlay === null
      ? null
      : { velocityScale: overlay.velocityScale, accelerationScale: overlay.accelerationScale };
  }

  /** How the marks layer last drew the marks: thinned (no numbers, small, translucent) when crowded. */
  marks(): { labels: boolean; viaRadius: number; viaAlpha: number; dotAlpha: number } {
    const { labels, viaRadius, viaAlpha, dotAlpha } = this.host.stage.painter.marksStyle;
    return { labels, viaRadius, viaAlpha, dotAlpha };
  }

  /** The Drive: the document's limits, the retimed lap time of the loop shown and the pacing. */
  drive(): { limits: unknown; lapTime: number | null; pacing: string; length: number } {
    const { store, playback } = this.host;
    const lapTime = playback.profile?.lapTime ?? null;
    return {
      limits: store.document.retime,
      lapTime,
      pacing: playback.pacing,
      length: this.host.scene().contour.length,
    };
  }

  /** The track: the document's keys, and the loop shown's verdict (attempts, failing edge samples, start). */
  track(): { keys: unknown; shown: null | Record<string, unknown> } {
    const t = this.host.scene().track ?? null;
    const failing = t === null ? 0 : t.failing.reduce((n, f) => n + f, 0);
    const shown = t && { attempts: t.attempts ?? null, fails: t.stats.fails, whole: t.whole, failing, start: t.start };
    return { keys: this.host.store.document.track, shown: shown || null };
  }

  /** What Export JSON would download now: the engine comparisons read it. */
  json(): string {
    return toJSON(this.host.scene().generated);
  }

  private toPage(world: Point): Point {
    const at = worldToScreen(this.host.stage.getView(), this.host.stage.getViewport(), world.x, world.y);
    const r = this.host.canvas.getBoundingClientRect();
    return { x: r.left + at.x, y: r.top + at.y };
  }

  /** Where via point i (or, with `handle`, the selected point's handle tip) is in the page, in CSS px. */
  viaPointOnScreen(i: number, handle?: "velocity" | "acceleration"): Point | null {
    const via = this.host.scene().contour.viaPoints;
    if (!Number.isInteger(i) || i < 0 || i >= via.length) return null;
    if (handle === undefined) return this.toPage(via[i]);
    const overlay = this.host.edit.overlay();
    if (overlay === null || overlay.selected !== i) return null;
    return this.toPage(handleTips(via[i], overlay)[handle]);
  }

  /** Where the curve is at time t in the page, in CSS px. */
  curvePointOnScreen(t: number): Point {
    return this.toPage(this.host.scene().contour.pointAt(t));
  }

  /** Display options and playback, for the benchmark: through the same paths as the panel. */
  configure(patch: Partial<ViewSettings["display"]> & { playing?: boolean }): void {
    const { playing, ...display } = patch;
    const { settings } = this.host;
    settings.update({ display: Object.freeze({ ...settings.current.display, ...display }) });
    if (playing !== undefined && playing !== this.host.playback.playing) this.host.togglePlay();
    this.host.requestDraw();
  }

  /**
   * Times `count` full redraws (contour, trail, arrows, plots), each flushed to pixels by a
   * one-pixel read. `cold`: drop the cached layers before each frame.
   */
  benchmark(count: number, cold: boolean): number[] {
    const { painter } = this.host.stage;
    const times: number[] = [];
    for (let k = 0; k < count; k++) {
      // One 60 Hz frame's advance at speed 1.
      const { playback } = this.host;
      playback.seek(advanceTime(this.host.scene().contour, playback.t, 1 / 60, 1, "time"));
      if (cold) painter.invalidate();
      times.push(this.timedFrame());
    }
    return times;
  }

  /**
   * Times `count` frames of a drag of via point `index` in edit mode: each moves it a little
   * (as a pointer move does: a live store step), then rebuilds and redraws what depends on it.
   * Ends the drag as a pointer release does: one history entry.
   */
  dragBenchmark(count: number, index: number): number[] {
    const { edit } = this.host;
    const start: ViaPoint = { ...this.host.scene().contour.viaPoints[index] };
    const times: number[] = [];
    let last = start;
    this.host.settings.update({ editing: true, selected: index });
    edit.beginDrag(index);
    for (let k = 1; k <= count; k++) {
      const started = performance.now();
      last = { ...start, x: start.x + (k % 40), y: start.y + ((3 * k) % 40) };
      edit.setPoint(index, last, false);
      times.push(this.timedFrame(started));
    }
    edit.endDrag();
    edit.setPoint(index, last, true);
    return times;
  }

  private timedFrame(started = performance.now()): number {
    const { painter, plots } = this.host.stage;
    this.host.renderNow();
    painter.flush();
    plots.painter.ctx.getImageData(0, 0, 1, 1);
    return performance.now() - started;
  }
}
