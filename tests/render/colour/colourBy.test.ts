// Colouring the loop by speed or curvature: the colour map is viridis with lightness rising, the
// range is the quantity's true extremes (against a fine independent scan), the legend is plain
// text, and the coloured curve is a few strokes, one per colour, whatever the polyline's length.

import { describe, expect, it } from "vitest";
import { contourStats, generate, type Contour } from "../../../src/core/index.ts";
import {
  BUCKET_COLOURS,
  COLOUR_BUCKETS,
  ContourPainter,
  DEFAULT_DISPLAY,
  LIGHT,
  VIRIDIS_STOPS,
  colourLegend,
  colourRange,
  fitView,
  formatValue,
  prepareScene,
  viridis,
  writeViridis,
  type Ctx2D,
} from "../../../src/render/index.ts";

/** CIE L* of an sRGB colour: the lightness viridis is built to raise steadily. */
function lightness(r: number, g: number, b: number): number {
  const lin = (c: number) => {
    const v = c / 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  };
  const y = 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
  return y > 216 / 24389 ? 116 * Math.cbrt(y) - 16 : (24389 / 27) * y;
}

describe("viridis", () => {
  it("has matplotlib's end colours", () => {
    // _viridis_data[0] = (0.267004, 0.004874, 0.329415), [255] = (0.993248, 0.906157, 0.143936).
    expect(viridis(0)).toBe("#440154");
    expect(viridis(1)).toBe("#fde725");
    expect(viridis(-3)).toBe("#440154");
    expect(viridis(7)).toBe("#fde725");
    expect(BUCKET_COLOURS[0]).toBe("#440154");
    expect(BUCKET_COLOURS[COLOUR_BUCKETS - 1]).toBe("#fde725");
    expect(VIRIDIS_STOPS).toHaveLength(18);
  });

  it("passes through its stops and interpolates between them", () => {
    const out = new Uint8Array(6);
    const last = VIRIDIS_STOPS.length - 1;
    VIRIDIS_STOPS.forEach((stop, k) => {
      writeViridis(k / last, out, 3);
      expect((out[3] << 16) | (out[4] << 8) | out[5]).toBe(stop);
    });
    // Halfway between matplotlib rows 120 and 135 (stops 8 and 9): row 127/128 is (0.127568, 0.566949, 0.550556).
    writeViridis(8.5 / last, out, 0);
    expect(Math.abs(out[0] - 0.127568 * 255)).toBeLessThan(3);
    expect(Math.abs(out[1] - 0.566949 * 255)).toBeLessThan(3);
    expect(Math.abs(out[2] - 0.550556 * 255)).toBeLessThan(3);
  });

  it("rises in lightness monotonically from end to end", () => {
    const out = new Uint8Array(3);
    let previous = -Infinity;
    for (let k = 0; k <= 1000; k++) {
      writeViridis(k / 1000, out, 0);
      const l = lightness(out[0], out[1], out[2]);
      expect(l).toBeGreaterThanOrEqual(previous - 0.25); // byte rounding, not the map, may wobble
      previous = Math.max(previous, l);
    }
    const ends = [0, 1].map((u) => {
      writeViridis(u, out, 0);
      return lightness(out[0], out[1], out[2]);
    });
    expect(ends[1] - ends[0]).toBeGreaterThan(60);
  });

  it("reads NaN as the middle colour", () => {
    expect(viridis(NaN)).toBe(viridis(0.5));
  });
});

/** The extremes over a very fine scan with the contour's own public methods. */
function scan(contour: Contour, perSegment: number) {
  let minSpeed = Infinity,
    maxSpeed = -Infinity,
    maxCurvature = 0;
  const count = contour.viaPointCount * perSegment;
  for (let k = 0; k < count; k++) {
    const t = (k / count) * contour.period;
    const v = contour.velocityAt(t);
    const speed = Math.hypot(v.x, v.y);
    minSpeed = Math.min(minSpeed, speed);
    maxSpeed = Math.max(maxSpeed, speed);
    const kappa = contour.curvatureAt(t);
    if (kappa !== null) maxCurvature = Math.max(maxCurvature, Math.abs(kappa));
  }
  return { minSpeed, maxSpeed, maxCurvature };
}

/** The share of the lap's length where |κ| > k, by a fine scan. */
function lengthBeyond(contour: Contour, k: number, perSegment: number): number {
  let beyond = 0,
    all = 0;
  const count = contour.viaPointCount * perSegment;
  for (let j = 0; j < count; j++) {
    const t = ((j + 0.5) / count) * contour.period;
    const v = contour.velocityAt(t);
    const ds = Math.hypot(v.x, v.y);
    const kappa = contour.curvatureAt(t);
    all += ds;
    if (kappa !== null && Math.abs(kappa) > k) beyond += ds;
  }
  return beyond / all;
}

/** Four via points on a circle of radius 100, run at constant speed: curvature nearly 1/100 throughout. */
function roundLoop(): Contour {
  const R = 100,
    w = Math.PI / 2;
  const via = [0, 1, 2, 3].map((k) => {
    const c = Math.cos(k * w),
      s = Math.sin(k * w);
    return { x: R * c, y: R * s, vx: -R * w * s, vy: R * w * c, ax: -R * w * w * c, ay: -R * w * w * s };
  });
  return generate({ viaPointCount: 4, stepSize: 1 }, "round", via).contour;
}

describe("colourRange", () => {
  it.each([
    [1, "range-one"],
    [2, "range-two"],
    [5, "range-five"],
    [12, "range-twelve"],
    [5, "misty-heron-42"],
  ])("speed: the exact min and max (core's contourStats), never inside a fine scan's (n = %i)", (n, seed) => {
    const { contour } = generate({ viaPointCount: n, stepSize: 2.5 }, seed);
    const fine = scan(contour, 20_000);
    const exact = contourStats(contour);
    const speed = colourRange(contour, "speed");
    expect(speed.clipped).toBe(false);
    expect(speed.max).toBeGreaterThanOrEqual(fine.maxSpeed);
    expect(speed.min).toBeLessThanOrEqual(fine.minSpeed);
    expect(Math.abs(speed.max / exact.maxSpeed.value - 1)).toBeLessThan(1e-9);
    expect(Math.abs(speed.min - exact.minSpeed.value)).toBeLessThan(1e-9 * exact.maxSpeed.value);
  });

  it.each([
    [1, "range-one"],
    [5, "range-five"],
    [12, "range-twelve"],
    [5, "misty-heron-42"],
  ])("curvature: symmetric, clipped to the 95th percentile by length past a few tight turns (n = %i)", (n, seed) => {
    const { contour } = generate({ viaPointCount: n, stepSize: 2.5 }, seed);
    const fine = scan(contour, 20_000);
    const curvature = colourRange(contour, "curvature");
    expect(curvature.min).toBe(-curvature.max);
    // These loops all have turns far tighter than the rest (max|κ| ≫ the 95th percentile).
    expect(curvature.clipped).toBe(true);
    expect(curvature.max).toBeLessThan(fine.maxCurvature);
    expect(Number(curvature.max.toPrecision(2))).toBe(curvature.max);
    expect(lengthBeyond(contour, curvature.max, 2000)).toBeLessThanOrEqual(0.05);
    expect(lengthBeyond(contour, curvature.max / 1.2, 2000)).toBeGreaterThan(0.05);
  });

  it("curvature of a round loop: ±max|κ| exactly, unclipped", () => {
    const contour = roundLoop();
    const fine = scan(contour, 20_000);
    const curvature = colourRange(contour, "curvature");
    expect(curvature.clipped).toBe(false);
    expect(curvature.max).toBeGreaterThanOrEqual(fine.maxCurvature);
    expect(curvature.max / fine.maxCurvature - 1).toBeLessThan(1e-7);
    expect(Math.abs(curvature.max / contourStats(contour).maxCurvature.value - 1)).toBeLessThan(1e-9);
    expect(curvature.max).toBeCloseTo(0.01, 3);
  });

  it("is computed once per contour", () => {
    const { contour } = generate({ viaPointCount: 6 }, "range-cache");
    expect(colourRange(contour, "speed")).toBe(colourRange(contour, "speed"));
    expect(colourRange(contour, "curvature")).not.toBe(colourRange(contour, "speed"));
  });

  it("gives a range for a loop of 10 000 via points (its cost is bench's to measure)", () => {
    const { contour } = generate({ viaPointCount: 10_000 }, "range-big");
    const speed = colourRange(contour, "speed");
    const curvature = colourRange(contour, "curvature");
    expect(speed.max).toBeGreaterThan(speed.min);
    expect(curvature.max).toBeGreaterThan(0);
  });
});

describe("colourLegend", () => {
  it("describes the range as text to 3 significant digits, with the map's stops", () => {
    const legend = colourLegend({ min: 0.0123456, max: 1234.56, clipped: false }, "speed");
    expect(legend).toMatchObject({ label: "speed", min: "0.0123", max: "1230", clipped: false });
    expect(legend.unit).toMatch(/time/);
    expect(legend.stops[0]).toBe("#440154");
    expect(legend.stops.at(-1)).toBe("#fde725");
    expect(legend.gradient).toMatch(/^linear-gradient\(to right, #440154, .*#fde725\)$/);
    const kappa = colourLegend({ min: -0.5, max: 0.5, clipped: true }, "curvature");
    expect([kappa.label, kappa.min, kappa.max, kappa.clipped]).toEqual(["curvature", "−0.5", "0.5", true]);
    expect(formatValue(2 / 3)).toBe("0.667");
    expect(formatValue(Infinity)).toBe("∞");
  });
});

describe("the coloured curve", () => {
  /** Counts strokes and the colours they use on a context that draws nothing. */
  function countingContext() {
    const colours = new Set<string>();
    let strokes = 0,
      strokeStyle = "";
    const ctx = new Proxy({ canvas: { width: 0, height: 0 } } as Record<string | symbol, unknown>, {
      get(target, key) {
        if (key === "stroke")
          return () => {
            strokes++;
            colours.add(strokeStyle);
          };
        if (key === "strokeStyle") return strokeStyle;
        if (key in target) return target[key];
        return () => {};
      },
      set(target, key, value) {
        if (key === "strokeStyle") strokeStyle = String(value);
        else target[key] = value;
        return true;
      },
    });
    return { ctx: ctx as unknown as Ctx2D, colours, strokes: () => strokes };
  }

  it.each(["speed", "curvature"] as const)(
    "by %s: at most one stroke per colour, for a loop of 10 000 via points",
    (by) => {
      const scene = prepareScene(generate({ viaPointCount: 10_000, randPointCount: 0 }, "many-colours"));
      const curve = countingContext(),
        marks = countingContext(),
        moving = countingContext();
      const painter = new ContourPainter({ curve: curve.ctx, marks: marks.ctx, moving: moving.ctx });
      const viewport = { width: 800, height: 600, dpr: 1 };
      painter.resize(viewport);
      const options = { ...DEFAULT_DISPLAY, colourBy: by, viaPoints: false, viaBox: false };
      const view = fitView(scene.contour.bounds, viewport);
      const line = scene.polyline(0.3 / view.scale);
      expect(line.count).toBeGreaterThan(50_000);
      painter.draw({ scene, view, t: 0, options, theme: LIGHT });
      expect(curve.strokes()).toBeLessThanOrEqual(COLOUR_BUCKETS);
      expect(curve.colours.size).toBeGreaterThan(COLOUR_BUCKETS / 2);
      for (const c of curve.colours) expect(BUCKET_COLOURS).toContain(c);

      // Pen mode grows the curve by a few strokes a frame, in the same colours.
      const pen = { ...options, mode: "pen" as const };
      painter.draw({ scene, view, t: 0.3 * scene.contour.period, options: pen, theme: LIGHT });
      const before = curve.strokes();
      moving.colours.clear();
      painter.draw({ scene, view, t: 0.31 * scene.contour.period, options: pen, theme: LIGHT });
      expect(curve.strokes() - before).toBeGreaterThan(0);
      expect(curve.strokes() - before).toBeLessThanOrEqual(COLOUR_BUCKETS);
      // The bit from the polyline to the tracing point, on the moving layer, in the curve's colour there.
      expect([...moving.colours].some((c) => BUCKET_COLOURS.includes(c))).toBe(true);
    },
  );

  it("keeps its colours in an edit-mode drag: the live segments are stroked in the map's colours", () => {
    const scene = prepareScene(generate({ viaPointCount: 8 }, "drag-colours"));
    const curve = countingContext(),
      marks = countingContext(),
      moving = countingContext();
    const painter = new ContourPainter({ curve: curve.ctx, marks: marks.ctx, moving: moving.ctx });
    const viewport = { width: 400, height: 300, dpr: 1 };
    painter.resize(viewport);
    const view = fitView(scene.contour.bounds, viewport);
    const edit = { selected: 3, velocityScale: 1, accelerationScale: 1, live: { id: 1, index: 3 } };
    const options = { ...DEFAULT_DISPLAY, colourBy: "speed" as const };
    painter.draw({ scene, view, t: 0, options, theme: LIGHT, edit });
    const stillColours = [...curve.colours];
    const liveColours = [...moving.colours].filter((c) => BUCKET_COLOURS.includes(c));
    expect(stillColours.length).toBeGreaterThan(3);
    for (const c of stillColours) expect(BUCKET_COLOURS).toContain(c);
    expect(liveColours.length).toBeGreaterThan(1);
  });
});
