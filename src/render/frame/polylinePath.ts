// The hot loop: a run of polyline points added to the current path in device pixels. The
// transform is done here in doubles (canvas paths are single precision, so world coordinates
// of a huge contour would lose the detail of a deep zoom), pieces outside the canvas lift the
// pen, and points closer than a quarter pixel to the last one are skipped.

export type DeviceTransform = readonly [number, number, number, number];

const MARGIN = 16;
const MIN_STEP = 0.25;

function outcode(x: number, y: number, w: number, h: number): number {
  return (x < -MARGIN ? 1 : x > w + MARGIN ? 2 : 0) | (y < -MARGIN ? 4 : y > h + MARGIN ? 8 : 0);
}

/** minX, minY, maxX, maxY of what was drawn, in device pixels (for clearing it next frame). */
export type DirtyBox = Float64Array;

export function emptyBox(box: DirtyBox): void {
  box[0] = box[1] = Infinity;
  box[2] = box[3] = -Infinity;
}

export function growBox(box: DirtyBox, x: number, y: number, pad: number): void {
  if (x - pad < box[0]) box[0] = x - pad;
  if (y - pad < box[1]) box[1] = y - pad;
  if (x + pad > box[2]) box[2] = x + pad;
  if (y + pad > box[3]) box[3] = y + pad;
}

/**
 * Adds points from..to (inclusive) of `xy` to ctx's path. `w`, `h`: the canvas in device
 * pixels. `box`, when given, grows to cover the points. No allocation.
 */
export function tracePolyline(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  xy: Float64Array,
  from: number,
  to: number,
  toDevice: DeviceTransform,
  w: number,
  h: number,
  box?: DirtyBox,
): void {
  if (to <= from) return;
  const [a, d, e, f] = toDevice;
  let px = a * xy[2 * from] + e;
  let py = d * xy[2 * from + 1] + f;
  let pc = outcode(px, py, w, h);
  let penDown = false;
  for (let k = from + 1; k <= to; k++) {
    const x = a * xy[2 * k] + e;
    const y = d * xy[2 * k + 1] + f;
    const c = outcode(x, y, w, h);
    if ((c & pc) !== 0) {
      // Both ends beyond the same edge: this piece cannot show.
      penDown = false;
      px = x;
      py = y;
      pc = c;
      continue;
    }
    if (!penDown) {
      ctx.moveTo(px, py);
      penDown = true;
    } else if (k < to && Math.abs(x - px) < MIN_STEP && Math.abs(y - py) < MIN_STEP) {
      continue; // too close to show; px, py stays the last drawn point
    }
    ctx.lineTo(x, y);
    if (box) {
      growBox(box, px, py, 0);
      growBox(box, x, y, 0);
    }
    px = x;
    py = y;
    pc = c;
  }
}

/**
 * Device pixels already holding a dot's centre, over one w×h surface: a second dot centred in
 * the same pixel adds nothing a viewer can see, and 10⁵ random points along a loop a few thousand
 * pixels long land mostly on pixels taken. Skipping them makes their cost that of the pixels
 * covered instead of the points. A stamp per pixel, so starting over clears nothing.
 */
export class PixelSet {
  private cells = new Uint8Array(0);
  private width = 0;
  private height = 0;
  private stamp = 0;

  /** Starts an empty set over a w×h grid of device pixels. */
  reset(w: number, h: number): void {
    const width = Math.max(0, Math.ceil(w));
    const height = Math.max(0, Math.ceil(h));
    if (width * height !== this.cells.length) {
      this.cells = new Uint8Array(width * height);
      this.stamp = 0;
    }
    this.width = width;
    this.height = height;
    if (++this.stamp === 256) {
      this.cells.fill(0);
      this.stamp = 1;
    }
  }

  /** Takes the pixel holding (x, y); false when it was taken already. Outside the grid: true. */
  take(x: number, y: number): boolean {
    if (!(x >= 0 && y >= 0 && x < this.width && y < this.height)) return true;
    const i = Math.floor(y) * this.width + Math.floor(x);
    if (this.cells[i] === this.stamp) return false;
    this.cells[i] = this.stamp;
    return true;
  }
}

/**
 * Adds a dot (a small square, cheap to fill by the thousand) for every pair of `xy`; with
 * `distinct`, only the first dot centred in each device pixel.
 */
export function traceDots(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  xy: Float64Array,
  toDevice: DeviceTransform,
  w: number,
  h: number,
  radius: number,
  round: boolean,
  distinct?: PixelSet,
): void {
  const [a, d, e, f] = toDevice;
  const n = xy.length >> 1;
  distinct?.reset(w, h);
  for (let k = 0; k < n; k++) {
    const x = a * xy[2 * k] + e;
    const y = d * xy[2 * k + 1] + f;
    if (x < -radius || y < -radius || x > w + radius || y > h + radius) continue;
    if (distinct !== undefined && !distinct.take(x, y)) continue;
    if (round) {
      ctx.moveTo(x + radius, y);
      ctx.arc(x, y, radius, 0, 2 * Math.PI);
    } else {
      ctx.rect(x - radius, y - radius, 2 * radius, 2 * radius);
    }
  }
}
