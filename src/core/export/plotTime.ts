// How long a pen plotter takes over a page: the pen-down length (every stroke, as written), the
// pen-up travel (from the home corner to each stroke's start, between strokes, and home again)
// and an estimated time at a pen speed and acceleration. Each move accelerates from rest to its
// speed and brakes to rest at its end (a trapezoid, or a triangle when it is too short); a
// stroke of a smooth loop is one move, its corners being gentle enough not to stop at.

import { show } from "../params/show.ts";

/** A plotter's speeds: mm/s with the pen down and up, and mm/s² to reach them. */
export interface PlotSpeeds {
  penDownSpeed: number;
  penUpSpeed: number;
  acceleration: number;
}

/**
 * The AxiDraw's defaults (axidraw_conf.py): speed_pendown 25 and speed_penup 75, in per cent of
 * speed_lim_xy_hr × 100/110 (8.6979 in/s), so 1.977 in/s = 50.2 mm/s and 5.930 in/s = 150.6 mm/s;
 * accel_rate 40 in/s² = 1016 mm/s².
 */
export const AXIDRAW_DEFAULTS: Readonly<PlotSpeeds> = Object.freeze({
  penDownSpeed: 50.2,
  penUpSpeed: 150.6,
  acceleration: 1016,
});

/** What plotTime found: lengths in mm, the estimate in seconds. */
export interface PlotTime {
  penDown: number;
  penUp: number;
  seconds: number;
}

/** Time for one move of `d` mm from rest to rest at top speed `v` and acceleration `a`. */
function moveTime(d: number, v: number, a: number): number {
  if (d <= 0) return 0;
  return d >= (v * v) / a ? d / v + v / a : 2 * Math.sqrt(d / a);
}

function checkSpeed(name: string, value: unknown): number {
  if (typeof value !== "number" || !(value > 0) || !Number.isFinite(value)) {
    throw new RangeError(`${name} must be a positive finite number, got ${show(value)}`);
  }
  return value;
}

/**
 * The plot time of strokes on a page, the pen starting and ending at the home corner (0, 0).
 * @param strokes - each a polyline, x and y in mm one after the other (a closed stroke repeats
 *   its first point at its end)
 * @param speeds - pen-down and pen-up speeds and acceleration (default: AXIDRAW_DEFAULTS)
 * @returns the pen-down length, the pen-up travel (mm) and the estimated seconds
 */
export function plotTime(strokes: readonly (readonly number[])[], speeds: PlotSpeeds = AXIDRAW_DEFAULTS): PlotTime {
  const down = checkSpeed("penDownSpeed", speeds.penDownSpeed);
  const up = checkSpeed("penUpSpeed", speeds.penUpSpeed);
  const a = checkSpeed("acceleration", speeds.acceleration);
  let penDown = 0;
  let penUp = 0;
  let seconds = 0;
  let x = 0;
  let y = 0;
  const travel = (tx: number, ty: number) => {
    const d = Math.sqrt((tx - x) * (tx - x) + (ty - y) * (ty - y));
    penUp += d;
    seconds += moveTime(d, up, a);
  };
  for (const xy of strokes) {
    if (xy.length < 2) continue;
    travel(xy[0], xy[1]);
    let length = 0;
    for (let k = 2; k + 1 < xy.length; k += 2) {
      const dx = xy[k] - xy[k - 2];
      const dy = xy[k + 1] - xy[k - 1];
      length += Math.sqrt(dx * dx + dy * dy);
    }
    penDown += length;
    seconds += moveTime(length, down, a);
    x = xy[xy.length - 2];
    y = xy[xy.length - 1];
  }
  travel(0, 0);
  return { penDown, penUp, seconds };
}
