// The painter's cached layers (curve, marks) are redrawn exactly when what they show changes.
// Which options each layer shows is declared once, OPTION_LAYERS in src/render/scene/options.ts; these
// tests hold the declaration to DisplayOptions and to what the painter really draws.

import { describe, expect, it } from "vitest";
import { generate } from "../../../src/core/index.ts";
import {
  ContourPainter,
  DARK,
  DEFAULT_DISPLAY,
  LIGHT,
  OPTION_LAYERS,
  fitView,
  layerOptions,
  prepareScene,
  type CachedLayer,
  type Ctx2D,
  type DisplayOptions,
  type Frame,
} from "../../../src/render/index.ts";

/** A 2D context that draws nothing and logs every call and every property set, in order. */
function loggingContext(): { ctx: Ctx2D; log: string[] } {
  const log: string[] = [];
  const state: Record<string | symbol, unknown> = { canvas: { width: 0, height: 0 } };
  const ctx = new Proxy(state, {
    get(target, key) {
      if (key in target) return target[key];
      return (...args: unknown[]) => {
        log.push(`${String(key)}(${args.join(",")})`);
      };
    },
    set(target, key, value) {
      target[key] = value;
      log.push(`${String(key)}=${String(value)}`);
      return true;
    },
  });
  return { ctx: ctx as unknown as Ctx2D, log };
}

function setUp() {
  const layers = { curve: loggingContext(), marks: loggingContext(), moving: loggingContext() };
  const painter = new ContourPainter({ curve: layers.curve.ctx, marks: layers.marks.ctx, moving: layers.moving.ctx });
  const viewport = { width: 320, height: 240, dpr: 1 };
  painter.resize(viewport);
  const scene = prepareScene(generate({ viaPointCount: 6, randPointCount: 5 }, "painter-cache-3"));
  const frame: Frame = {
    scene,
    view: fitView(scene.contour.bounds, viewport),
    t: scene.contour.period * 0.4,
    options: { ...DEFAULT_DISPLAY },
    theme: LIGHT,
  };
  const clear = () => {
    for (const layer of Object.values(layers)) layer.log.length = 0;
  };
  /** Draws `next` and says which cached layers were redrawn. */
  const redrawn = (next: Frame): CachedLayer[] => {
    clear();
    painter.draw(next);
    const out: CachedLayer[] = [];
    if (layers.curve.log.some((call) => call.startsWith("fillRect("))) out.push("curve"); // the background
    if (layers.marks.log.some((call) => call.startsWith("clearRect(0,0,"))) out.push("marks");
    return out;
  };
  return { painter, layers, frame, redrawn, clear };
}

/** Another valid value of option `name`. */
function otherValue(name: keyof DisplayOptions, value: unknown): unknown {
  if (typeof value === "boolean") return !value;
  if (typeof value === "number") return value + 1;
  if (name === "mode") return value === "pen" ? "trail" : "pen";
  if (name === "colourBy") return value === "none" ? "speed" : "none";
  throw new Error(`the test knows no other value of option ${name}: add one to otherValue()`);
}

const NAMES = Object.keys(DEFAULT_DISPLAY) as (keyof DisplayOptions)[];

describe("OPTION_LAYERS", () => {
  it("declares every display option, and nothing else", () => {
    expect(Object.keys(OPTION_LAYERS).sort()).toEqual([...NAMES].sort());
  });

  it("reads back as each layer's options", () => {
    expect(layerOptions("curve")).toEqual(["mode", "colourSegments", "colourBy", "lineWidth"]);
    for (const name of layerOptions("marks")) expect(OPTION_LAYERS[name]).toContain("marks");
  });
});

describe("ContourPainter's layer cache", () => {
  it("redraws nothing cached for the same picture, even from a new but equal options object", () => {
    const { frame, redrawn } = setUp();
    expect(redrawn(frame)).toEqual(["curve", "marks"]);
    expect(redrawn(frame)).toEqual([]);
    expect(redrawn({ ...frame, options: { ...frame.options } })).toEqual([]);
  });

  it.each(NAMES)("a change of %s redraws exactly the layers OPTION_LAYERS gives it", (name) => {
    const { frame, redrawn } = setUp();
    redrawn(frame);
    const options = { ...frame.options, [name]: otherValue(name, frame.options[name]) };
    expect(redrawn({ ...frame, options })).toEqual(OPTION_LAYERS[name]);
  });

  it.each(NAMES)("%s changes a cached layer's drawing only if OPTION_LAYERS says it shows there", (name) => {
    // The declaration against the drawing itself: a field that changes what a layer draws but
    // is not declared for it would leave that layer stale.
    const { painter, layers, frame, clear } = setUp();
    const drawing = (options: DisplayOptions) => {
      painter.invalidate();
      clear();
      painter.draw({ ...frame, options });
      return { curve: [...layers.curve.log], marks: [...layers.marks.log] };
    };
    for (const mode of ["trail", "pen"] as const) {
      const base = { ...DEFAULT_DISPLAY, mode, viaPoints: true, viaNumbers: true, naivePoints: true };
      const before = drawing(base);
      const after = drawing({ ...base, [name]: otherValue(name, base[name]) });
      for (const layer of ["curve", "marks"] as const) {
        if (before[layer].join("\n") !== after[layer].join("\n")) expect(OPTION_LAYERS[name]).toContain(layer);
      }
    }
  });

  it.each(["speed", "curvature"] as const)(
    "colouring by %s redraws the curve layer only, and each change of it the curve again",
    (by) => {
      const { frame, redrawn } = setUp();
      redrawn(frame);
      const coloured = { ...frame, options: { ...frame.options, colourBy: by } };
      expect(redrawn(coloured)).toEqual(["curve"]);
      expect(redrawn(coloured)).toEqual([]);
      const other = by === "speed" ? "curvature" : "speed";
      expect(redrawn({ ...frame, options: { ...frame.options, colourBy: other } })).toEqual(["curve"]);
      expect(redrawn(frame)).toEqual(["curve"]);
      // In pen mode too: the curve grows in the same colours without a redraw.
      const pen = { ...coloured, options: { ...coloured.options, mode: "pen" as const } };
      redrawn(pen);
      expect(redrawn({ ...pen, t: pen.t * 1.1 })).toEqual([]);
    },
  );

  it("redraws both for a new theme, scene, view or size, and the curve for a new time in pen mode only when going back", () => {
    const { painter, frame, redrawn } = setUp();
    redrawn(frame);
    expect(redrawn({ ...frame, theme: DARK })).toEqual(["curve", "marks"]);
    expect(redrawn({ ...frame, theme: DARK })).toEqual([]);
    const scene = prepareScene(generate({ viaPointCount: 6 }, "painter-cache-4"));
    expect(redrawn({ ...frame, theme: DARK, scene })).toEqual(["curve", "marks"]);
    const view = { ...frame.view, cx: frame.view.cx + 1 };
    expect(redrawn({ ...frame, theme: DARK, scene, view })).toEqual(["curve", "marks"]);
    painter.resize({ width: 321, height: 240, dpr: 1 });
    expect(redrawn({ ...frame, theme: DARK, scene, view })).toEqual(["curve", "marks"]);

    const pen = { ...frame, options: { ...frame.options, mode: "pen" as const } };
    redrawn(pen);
    expect(redrawn({ ...pen, t: pen.t * 1.1 })).toEqual([]); // grows from where it stopped
    expect(redrawn({ ...pen, t: pen.t * 0.5 })).toEqual(["curve"]); // a new lap starts afresh
  });
});
