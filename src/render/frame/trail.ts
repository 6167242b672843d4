// The trail: the last stretch of the lap behind the tracing point, in chunks that fade with age.
// Drawn on the moving layer each frame, from the polyline and the exact point.

import type { DisplayOptions } from "../scene/options.ts";
import { indexAtTime, type Scene, type ScenePolyline } from "../scene/scene.ts";
import type { Theme } from "../colour/theme.ts";
import type { Surface } from "./layer.ts";
import { tracePolyline, type DeviceTransform, type DirtyBox } from "./polylinePath.ts";

const TRAIL_CHUNKS = 8;

/**
 * The last stretch of the lap behind the tracing point, fading with age: in the trail colour,
 * or (colourBy) in the curve's own colours, which a plain trail would hide where it matters.
 */
export function drawTrail(
  surface: Surface,
  scene: Scene,
  line: ScenePolyline,
  t: number,
  pointX: number,
  pointY: number,
  options: DisplayOptions,
  theme: Theme,
  box: DirtyBox,
): void {
  const { period, stepSize } = scene.contour;
  const span = Math.min(0.25 * period, 1.5 * stepSize);
  const { ctx, width, height } = surface;
  const toDevice: DeviceTransform = surface.toDevice;
  ctx.lineWidth = (options.lineWidth + 1.5) * surface.dpr;
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  ctx.strokeStyle = theme.trail;
  // Coloured only with colour-by's strokes (a widget loads them with the feature).
  const by = surface.colour === undefined ? "none" : options.colourBy;
  const colour = surface.colour;
  // Plain: added to the chunk's path. Coloured: stroked at once, a stroke per colour there.
  const piece = (from: number, to: number) => {
    if (by === "none") tracePolyline(ctx, line.xy, from, to, toDevice, width, height, box);
    else colour?.stroke(surface, scene, line, from, to, by, box);
  };
  const current = indexAtTime(line, t);
  for (let age = TRAIL_CHUNKS - 1; age >= 0; age--) {
    ctx.globalAlpha = 0.9 * (1 - age / TRAIL_CHUNKS);
    ctx.beginPath();
    // Chunk `age` (0: the newest) covers times start…end.
    let start = t - (span * (age + 1)) / TRAIL_CHUNKS;
    const end = t - (span * age) / TRAIL_CHUNKS;
    if (start < 0) {
      // Just after t = 0 the older chunks lie at the end of the lap: a chunk wholly there
      // stops at its own end (else it overdraws newer ones and adds a piece at t = 0).
      const whole = age > 0 && end <= 0;
      const to = whole ? Math.min(line.count - 1, indexAtTime(line, end + period) + 1) : line.count - 1;
      piece(indexAtTime(line, start + period), to);
      if (whole) {
        ctx.stroke();
        continue;
      }
      start = 0;
    }
    const from = indexAtTime(line, start);
    if (age === 0) {
      piece(from, current);
      if (by !== "none") {
        ctx.strokeStyle = colour?.at(scene, line, by, current) ?? theme.trail;
        ctx.beginPath();
      }
      if (current === from || by !== "none")
        ctx.moveTo(
          toDevice[0] * line.xy[2 * current] + toDevice[2],
          toDevice[1] * line.xy[2 * current + 1] + toDevice[3],
        );
      ctx.lineTo(pointX, pointY);
    } else {
      piece(from, Math.min(line.count - 1, indexAtTime(line, end) + 1));
    }
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}
