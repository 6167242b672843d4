// The ROS map of a track, for nav2_map_server and f1tenth_gym: an 8-bit greyscale PNG, free (254,
// white) where a pixel's centre lies between the two edges, occupied (0, black) elsewhere, and its
// YAML. map_server's convention: `origin` is the map-frame pose of the image's lower-left corner,
// `resolution` metres a pixel, rows run top-down, so pixel (column c, row r) covers
// x ∈ [ox + c·res, ox + (c+1)·res), y ∈ [oy + (H−1−r)·res, oy + (H−r)·res). World y points up, as the
// map's does: map (x, y) = world (x, y) × scale, no flip. The origin is written with 9 decimals and
// the rasteriser uses the very numbers written, so a reader maps world points to the same pixels.

import { trackEdges } from "../track/edges.ts";
import type { TrackLoop } from "../track/handTrack.ts";
import { exactNumber, roundedNumber } from "../export/exactNumber.ts";
import { show } from "../params/show.ts";
import { checkGeneratedTrack, checkOptionNames, commentSeed, numberOption } from "./common.ts";
import { encodeGreyPNG } from "./png.ts";

/** Pixels a map may have at most (about 7 071 × 7 071). */
export const MAX_MAP_PIXELS = 50_000_000;
/** The default resolution: the finest of 0.05, 0.1, 0.2, 0.5, 1, 2, 5 … m/pixel giving at most this many pixels a side. */
export const DEFAULT_MAP_SIDE = 4000;
/** A track narrower than this many pixels is refused (its free cells would not form a ring). */
export const MIN_TRACK_PIXELS = 2;
export const FREE = 254;
export const OCCUPIED = 0;

/** toRosMap's options: the unit scale, the resolution, the border and the PNG's name in the YAML. */
export interface RosMapOptions {
  /** Metres per world unit (default 1). */
  scale?: number;
  /** Metres per pixel, 1e-6 … 1e6 (default: see DEFAULT_MAP_SIDE). */
  resolution?: number;
  /** Occupied margin around the track's outer edge, in metres (default: the track's width). */
  border?: number;
  /** The PNG's file name as the YAML names it (default "map.png"). */
  image?: string;
}

/** A ROS map: the PNG's bytes and the YAML that names it. */
export interface RosMap {
  png: Uint8Array<ArrayBuffer>;
  yaml: string;
}

/** Row crossings of the two edge polygons, even-odd filled at the pixel centres. */
function rasterise(
  rings: readonly Float64Array[],
  W: number,
  H: number,
  ox: number,
  oy: number,
  res: number,
): Uint8Array {
  const rowY = (r: number) => oy + (H - r - 0.5) * res;
  const rowOf = (y: number) => Math.floor(H - 0.5 - (y - oy) / res);
  // Each segment crosses the rows whose centre y is in [min y, max y): counted, then filled.
  const counts = new Uint32Array(H + 1);
  const each = (visit: (r: number, x: number) => void) => {
    for (const ring of rings) {
      const n = ring.length / 2;
      for (let k = 0; k < n; k++) {
        const j = (k + 1) % n;
        let xa = ring[2 * k];
        let ya = ring[2 * k + 1];
        let xb = ring[2 * j];
        let yb = ring[2 * j + 1];
        if (ya === yb) continue;
        if (ya > yb) [xa, ya, xb, yb] = [xb, yb, xa, ya];
        const from = Math.max(0, rowOf(yb) - 1);
        const to = Math.min(H - 1, rowOf(ya) + 1);
        for (let r = from; r <= to; r++) {
          const yc = rowY(r);
          if (yc >= ya && yc < yb) visit(r, xa + ((yc - ya) * (xb - xa)) / (yb - ya));
        }
      }
    }
  };
  each((r) => counts[r + 1]++);
  for (let r = 0; r < H; r++) counts[r + 1] += counts[r];
  const xs = new Float64Array(counts[H]);
  const fill = counts.slice(0, H);
  each((r, x) => (xs[fill[r]++] = x));
  const pixels = new Uint8Array(W * H); // OCCUPIED = 0
  for (let r = 0; r < H; r++) {
    const row = xs.subarray(counts[r], counts[r + 1]).sort();
    for (let i = 0; i + 1 < row.length; i += 2) {
      const c0 = Math.max(0, Math.ceil((row[i] - ox) / res - 0.5));
      const c1 = Math.min(W, Math.ceil((row[i + 1] - ox) / res - 0.5));
      pixels.fill(FREE, r * W + c0, r * W + Math.max(c0, c1));
    }
  }
  return pixels;
}

/** The first of 0.05, 0.1, 0.2, 0.5, 1, 2, 5, … m/pixel with at most DEFAULT_MAP_SIDE pixels on the longer side. */
function defaultResolution(extent: number): number {
  for (let e = -2; e < 12; e++) {
    for (const m of e === -2 ? [5] : [1, 2, 5]) {
      const res = Number(`${m}e${e}`);
      if (extent / res <= DEFAULT_MAP_SIDE) return res;
    }
  }
  return 1e12;
}

/** A decimal that YAML 1.1 and 1.2 readers all take as a float: no exponent, a point. */
function yamlNumber(text: string): string {
  return text.includes(".") ? text : `${text}.0`;
}

/**
 * The track as a ROS occupancy map: the PNG and its YAML (nav2_map_server, f1tenth_gym).
 * @param generated - the result of generateTrack
 * @param options - scale (m per world unit, default 1), resolution (m/pixel), border (m), image (the PNG's name)
 * @returns { png, yaml }
 * @throws TypeError or RangeError naming a bad option, its value and its range, a map over
 *   MAX_MAP_PIXELS, or a track narrower than MIN_TRACK_PIXELS at that resolution
 * @example
 * const { png, yaml } = toRosMap(generateTrack({}, "misty-heron-42", { width: 20, gap: 10 }), { scale: 0.1, image: "track.png" });
 */
export function toRosMap(generated: TrackLoop, options?: RosMapOptions): RosMap {
  const g = checkGeneratedTrack(generated, "toRosMap");
  const o = checkOptionNames("toRosMap", options, ["scale", "resolution", "border", "image"]);
  const scale = numberOption("scale", o.scale, 1, 1e9, "metres per world unit");
  const width = g.track.width * scale;
  const border = numberOption("border", o.border, width, 1e9, "metres", true);
  const image = o.image ?? "map.png";
  if (typeof image !== "string" || !/^[^\p{Cc}\p{Zl}\p{Zp}]{1,255}$/u.test(image))
    throw new TypeError(
      `image must be a file name of 1 to 255 characters without control characters, got ${show(image)}`,
    );
  const b = g.contour.bounds;
  // The edges reach at most w/2 beyond the centre line's box.
  const extent = Math.max(b.maxX - b.minX, b.maxY - b.minY) * scale + width + 2 * border;
  const res = numberOption(
    "resolution",
    o.resolution,
    defaultResolution(extent),
    1e6,
    "metres per pixel, at least 1e-6",
  );
  if (res < 1e-6) throw new RangeError(`resolution must be from 1e-6 to 1e6 metres per pixel, got ${show(res)}`);
  if (width / res < MIN_TRACK_PIXELS) {
    throw new RangeError(
      `the track is ${roundedNumber(width / res, 3)} pixels wide at resolution ${exactNumber(res)} m/pixel, fewer than ${MIN_TRACK_PIXELS}: use a resolution of at most ${exactNumber(width / MIN_TRACK_PIXELS)}`,
    );
  }
  const halfW = 0.5 * width;
  const minX = b.minX * scale - halfW - border;
  const minY = b.minY * scale - halfW - border;
  const W = Math.ceil((b.maxX * scale + halfW + border - minX) / res) + 1;
  const H = Math.ceil((b.maxY * scale + halfW + border - minY) / res) + 1;
  if (!(W * H <= MAX_MAP_PIXELS)) {
    const at = roundedNumber(res * Math.sqrt((W * H) / MAX_MAP_PIXELS) * 1.05, 6);
    throw new RangeError(
      `the map would be ${W} × ${H} = ${W * H} pixels at resolution ${exactNumber(res)} m/pixel, more than the ${MAX_MAP_PIXELS} allowed: use a resolution of about ${at} or more, or a smaller border`,
    );
  }
  const oxText = yamlNumber(roundedNumber(Math.floor(minX / res) * res, 9));
  const oyText = yamlNumber(roundedNumber(Math.floor(minY / res) * res, 9));
  const ox = Number(oxText);
  const oy = Number(oyText);
  // Edge samples half a pixel apart along the centre line: each chord within an eighth of a pixel of its edge.
  const count = Math.min(400_000, Math.max(256, Math.ceil((2 * g.contour.length * scale) / res)));
  const edges = trackEdges(g.contour, g.track.width, count, g.track.start.s);
  const rings = [edges.left, edges.right].map((ring) => ring.map((v) => v * scale));
  const pixels = rasterise(rings, W, H, ox, oy, res);
  const { start } = g.track;
  const yaml = [
    `# quintic-loops track ${commentSeed(g.seed)}: width ${exactNumber(width)} m, free (${FREE}) between the edges, occupied (${OCCUPIED}) elsewhere; ${W} × ${H} pixels.`,
    `# Map x, y = world x, y × ${exactNumber(scale)}; the start pose: x ${exactNumber(start.x * scale)}, y ${exactNumber(start.y * scale)}, heading ${exactNumber(start.dx)}, ${exactNumber(start.dy)}.`,
    `image: ${JSON.stringify(image)}`,
    `resolution: ${yamlNumber(exactNumber(res))}`,
    `origin: [${oxText}, ${oyText}, 0.0]`,
    "negate: 0",
    "occupied_thresh: 0.65",
    "free_thresh: 0.196",
    "mode: trinary",
  ].join("\n");
  return { png: encodeGreyPNG(W, H, pixels), yaml: `${yaml}\n` };
}
