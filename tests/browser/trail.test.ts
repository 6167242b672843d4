// The fading trail just after the tracing point passes t = 0: every chunk stays on its own
// stretch of the lap. Runs the real painter on a recording 2D context, so it needs no page.

import { describe, expect, it } from "vitest";
import { generate } from "../../src/core/index.ts";
import {
  ContourPainter,
  DEFAULT_DISPLAY,
  LIGHT,
  TOLERANCE_PX,
  deviceTransform,
  fitView,
  prepareScene,
  type Ctx2D,
} from "../../src/render/index.ts";

/** A 2D context that does nothing but remember each stroked path's points. */
function recorder(): { ctx: Ctx2D; strokes: [number, number][][] } {
  const strokes: [number, number][][] = [];
  let points: [number, number][] = [];
  const state: Record<string | symbol, unknown> = { canvas: { width: 0, height: 0 } };
  const ctx = new Proxy(state, {
    get(target, key) {
      if (key in target) return target[key];
      if (key === "beginPath") return () => (points = []);
      if (key === "moveTo" || key === "lineTo") return (x: number, y: number) => points.push([x, y]);
      if (key === "stroke") return () => strokes.push(points);
      return () => undefined;
    },
    set(target, key, value) {
      target[key] = value;
      return true;
    },
  });
  return { ctx: ctx as unknown as Ctx2D, strokes };
}

describe("the fading trail", () => {
  it("just after t = 0, each chunk draws only its own part of the lap", () => {
    const scene = prepareScene(generate({}, "trail-wrap-1"));
    const { period, stepSize } = scene.contour;
    const moving = recorder();
    const painter = new ContourPainter({ curve: recorder().ctx, marks: recorder().ctx, moving: moving.ctx });
    const viewport = { width: 400, height: 300, dpr: 1 };
    painter.resize(viewport);
    const view = fitView(scene.contour.bounds, viewport);
    const span = Math.min(0.25 * period, 1.5 * stepSize); // as the painter's
    const t = 0.3 * span; // chunks 3..7 lie wholly before 0, chunk 2 straddles it
    const options = { ...DEFAULT_DISPLAY, viaBox: false, viaPoints: false, randomPoints: false, tracer: false };
    painter.draw({ scene, view, t, options, theme: LIGHT });

    const line = scene.polyline(TOLERANCE_PX / view.scale);
    const tf = deviceTransform(view, viewport);
    const timesAt = new Map<string, number[]>();
    let gap = 0;
    for (let k = 0; k < line.count; k++) {
      const key = `${tf[0] * line.xy[2 * k] + tf[2]},${tf[1] * line.xy[2 * k + 1] + tf[3]}`;
      timesAt.set(key, [...(timesAt.get(key) ?? []), line.t[k]]);
      if (k > 0) gap = Math.max(gap, line.t[k] - line.t[k - 1]);
    }
    const chunks = 8;
    expect(moving.strokes).toHaveLength(chunks);
    moving.strokes.forEach((points, i) => {
      const j = chunks - 1 - i; // oldest first
      const a = t - (span * (j + 1)) / chunks - gap,
        b = t - (span * j) / chunks + gap;
      const within = (time: number) => time - a - Math.floor((time - a) / period) * period <= b - a;
      expect(points.length).toBeGreaterThan(0);
      for (const [x, y] of points) {
        const times = timesAt.get(`${x},${y}`);
        if (times === undefined && j === 0) continue; // the tracing point itself
        expect(times?.some(within), `chunk ${j}: point ${x},${y} at t = ${String(times)} is outside [${a}, ${b}]`).toBe(
          true,
        );
      }
    });
  });
});
