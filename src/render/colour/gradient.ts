// Viridis's stops (colourMap.ts interpolates them) and the map as a CSS gradient: constants a
// stylesheet needs (the widget's legend bar) without the map's tables or colour-by's figures.

/** sRGB stops, 0xRRGGBB, at u = k / 17 (matplotlib's _viridis_data rows 0, 15, …, 255, rounded). */
export const VIRIDIS_STOPS: readonly number[] = Object.freeze([
  0x440154, 0x481769, 0x472a7a, 0x433d84, 0x3d4e8a, 0x355e8d, 0x2e6d8e, 0x297b8e, 0x23898e, 0x1f978b, 0x21a585,
  0x2eb37c, 0x46c06f, 0x65cb5e, 0x89d548, 0xb0dd2f, 0xd8e219, 0xfde725,
]);

/** The colour map's stops as CSS colours, low to high. */
export const VIRIDIS_STOP_COLOURS: readonly string[] = Object.freeze(
  VIRIDIS_STOPS.map((c) => `#${c.toString(16).padStart(6, "0")}`),
);
/** The colour map as a CSS linear-gradient, left (low) to right (high): constant, so it can live in a stylesheet. */
export const VIRIDIS_GRADIENT = `linear-gradient(to right, ${VIRIDIS_STOP_COLOURS.join(", ")})`;
