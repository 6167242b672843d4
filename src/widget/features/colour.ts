// Colour by speed or curvature, loaded with the first `colour-by` (../lazy.ts): the painter's
// colour step (render's COLOUR_STEPS, the coloured strokes) and the legend's range and figures.

import { COLOUR_STEPS } from "../../render/frame/colourRuns.ts";

export { colourLegend, colourRange } from "../../render/colour/colourBy.ts";

/** The painter steps colour-by adds (render's LoopPainter.addSteps). */
export const PAINT_STEPS = { colour: COLOUR_STEPS } as const;
