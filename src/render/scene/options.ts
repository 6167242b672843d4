// What to show. Plain data, so the app can keep it in lil-gui and the widget in attributes.

import type { ColourBy } from "../colour/colourBy.ts";

/** How the loop is drawn: "trail" (the whole loop and a fading trail) or "pen" (drawn behind the point). */
export type DrawMode = "pen" | "trail";

export interface DisplayOptions {
  /** pen: the curve appears behind the tracing point; trail: whole curve plus a fading trail. */
  mode: DrawMode;
  viaPoints: boolean;
  viaNumbers: boolean;
  /** The box the via points are drawn from (MIN/MAX_X/Y_POS). */
  viaBox: boolean;
  colourSegments: boolean;
  /** Colour the curve by speed or by curvature (viridis); takes precedence over colourSegments. */
  colourBy: ColourBy;
  randomPoints: boolean;
  /** The naive uniform-in-t sample, beside the uniform-in-length one. */
  naivePoints: boolean;
  tracer: boolean;
  velocity: boolean;
  acceleration: boolean;
  /** Curve width in CSS pixels. */
  lineWidth: number;
}

export const DEFAULT_DISPLAY: Readonly<DisplayOptions> = Object.freeze({
  mode: "trail",
  viaPoints: true,
  viaNumbers: true,
  viaBox: true,
  colourSegments: false,
  colourBy: "none",
  randomPoints: true,
  naivePoints: false,
  tracer: true,
  velocity: false,
  acceleration: false,
  lineWidth: 1.5,
});

/** The painter's cached layers. The moving parts are redrawn every frame and need no entry. */
export type CachedLayer = "curve" | "marks";

/**
 * The cached layers each option shows in: a layer is redrawn when one of its options changes.
 * The type demands every field of DisplayOptions, so a new option cannot leave a stale picture
 * (and tests/render/frame/painterLayers.test.ts checks DEFAULT_DISPLAY against it). [] means the moving parts only.
 */
export const OPTION_LAYERS: { readonly [K in keyof DisplayOptions]: readonly CachedLayer[] } = Object.freeze({
  mode: ["curve"],
  viaPoints: ["marks"],
  viaNumbers: ["marks"],
  viaBox: ["marks"],
  colourSegments: ["curve"],
  colourBy: ["curve"],
  randomPoints: ["marks"],
  naivePoints: ["marks"],
  tracer: [],
  velocity: [],
  acceleration: [],
  lineWidth: ["curve"],
});

/** The options a cached layer depends on (OPTION_LAYERS read the other way). */
export function layerOptions(layer: CachedLayer): readonly (keyof DisplayOptions)[] {
  return (Object.keys(OPTION_LAYERS) as (keyof DisplayOptions)[]).filter((name) => OPTION_LAYERS[name].includes(layer));
}
