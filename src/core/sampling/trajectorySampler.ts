// The trajectory table's rows, filled in order (trajectoryColumns.ts has its shape and checks).
// Every value is the facade's own: the row at t is pointAt(t), velocityAt(t) … bit for bit (the
// same locateTime and Horner forms), then multiplied by the lap duration's powers of q, so the
// time-scaling identities hold exactly. s by time is the one column that is not a plain
// evaluation: lengthAt per row would integrate from each piece's start again (O(rows²) within a
// piece at 10^6 rows), so s is integrated row to row instead, with the rows' own derivatives:
// the quintic Hermite rule ∫ = h(f0+f1)/2 + h²(f0'−f1')/10 + h³(f0''+f1'')/120 on the speed f = |P'|,
// whose f, f', f'' come from P', P'', P''' that the row computes anyway. It is accepted where it
// agrees with the cubic Hermite rule h(f0+f1)/2 + h²(f0'−f1')/12 to 1e-11 of itself (the cubic's
// error estimates it, and the quintic's is smaller by h²·f⁽⁶⁾/f⁽⁴⁾), and where the step is at most
// an eighth of the arc-length piece (so the estimate is in its asymptotic regime); a longer step
// (at 10^6 rows on 10^4 segments) is cut into up to 8 equal substeps. A (sub)step the cubic test
// rejects takes the rule on its two halves (one node more) if that agrees with the whole to 1e-10
// (the quintic's error falls 64-fold a halving, so the halves are off by about 1/63 of that;
// measured: within 2e-13 of lengthAt at 10^6 rows on 10^4 segments). Where that fails too, as
// near a stall, the adaptive Gauss–Kronrod rule of lengthAt integrates the step. The sum restarts
// at each piece's start s, so s keeps lengthAt's 1e-10 accuracy.

import { RECORD } from "../arcLength/table.ts";
import type { ContourData } from "../contour/contourData.ts";
import { SEGMENT_STRIDE } from "../spline/segments.ts";
import { integrateAdaptively, SpeedIntegrand } from "../arcLength/speed.ts";
import type { CheckedTrajectoryOptions, TrajectoryColumns } from "./trajectoryColumns.ts";

/** A step up to this many times the rule's longest is integrated in substeps, a longer one adaptively. */
const MAX_SUBSTEPS = 8;
/** Agreement of the cubic rule with the quintic that lets the quintic stand (relative). */
const AGREEMENT = 1e-11;
/** Agreement of the quintic rule with its two halves' that lets the halves stand (relative). */
const HALVING_AGREEMENT = 1e-10;

/**
 * Fills a trajectory's rows in order, a batch at a time, keeping s's running integral between
 * batches. Rows come segment by segment (by time and by length alike), so the rows are filled a
 * run at a time, one run a segment, with the segment's polynomials in locals and the products of
 * their derivatives' constants made once: the same doubles, evaluated in the same order, as
 * segments.ts's Horner forms. By time, a run's end row is found from the segment's end time
 * (checked against the rows' own segments), so that a row costs no search.
 */
export class TrajectorySampler {
  /** The next row to fill. */
  row = 0;
  private readonly f = new SpeedIntegrand();
  private readonly timeScale: number;
  private readonly q1: number;
  private readonly q2: number;
  private readonly q3: number;
  // The running integral of s (by time): its segment and piece, the piece's w-width, the sum so
  // far in the piece, and the last node's w, speed and its slopes.
  private segment = -1;
  private piece = -1;
  private pieceEnd = 0;
  private sum = 0;
  private carry = 0;
  private w0 = 0;
  private f0 = 0;
  private d0 = 0;
  private e0 = 0;

  constructor(
    private readonly data: ContourData,
    readonly options: CheckedTrajectoryOptions,
  ) {
    const period = data.count * data.stepSize;
    const q = period / options.duration;
    this.timeScale = options.duration / period;
    this.q1 = q;
    this.q2 = q * q;
    this.q3 = this.q2 * q;
  }

  /** Rows row … row + rows − 1 into columns[·][0 … rows − 1]. */
  fill(columns: TrajectoryColumns, rows: number): void {
    if (this.options.by === "time") this.fillByTime(columns, rows);
    else this.fillByLength(columns, rows);
    this.row += rows;
  }

  /** The segment row k falls in, by time: locateTime's, for t = k·n·T/m already in [0, n·T). */
  private segmentOfRow(k: number): number {
    const T = this.data.stepSize;
    const n = this.data.count;
    const segment = Math.floor((k * ((n * T) / this.options.count)) / T);
    return segment >= n ? n - 1 : segment;
  }

  private fillByTime(columns: TrajectoryColumns, rows: number): void {
    const { data, timeScale, q1, q2, q3 } = this;
    const { t: ct, s: cs, x: cx, y: cy, vx: cvx, vy: cvy, ax: cax, ay: cay, jx: cjx, jy: cjy } = columns;
    const cspeed = columns.speed;
    const ck = columns.curvature;
    const c = data.coef;
    const T = data.stepSize;
    const n = data.count;
    const step = (n * T) / this.options.count;
    const { records, firstPiece, pieceLength } = data.arcLength;
    // As velocityAt, accelerationAt and jerkAt scale, so that q = 1 gives their bits.
    const k1 = 1 / T;
    const k2 = 1 / (T * T);
    const k3 = 1 / (T * T * T);
    // The running integral's state, in locals for the loop.
    let { piece, pieceEnd, sum, carry, w0, f0, d0, e0 } = this;
    let pieceStart = piece >= 0 ? records[piece * RECORD] : 0;
    const first = this.row;
    const stop = first + rows;
    let k = first;
    while (k < stop) {
      const segment = this.segmentOfRow(k);
      // The run: rows k … end − 1, those of this segment (segmentOfRow never falls as k rises).
      let end = Math.ceil(((segment + 1) * T) / step);
      end = end > stop ? stop : end < k + 1 ? k + 1 : end;
      while (end > k + 1 && this.segmentOfRow(end - 1) > segment) end--;
      while (end < stop && this.segmentOfRow(end) === segment) end++;
      if (segment !== this.segment) {
        this.segment = segment;
        this.f.load(c, segment);
        piece = -1;
      }
      const o = segment * SEGMENT_STRIDE;
      const x0 = c[o],
        x1 = c[o + 1],
        x2 = c[o + 2],
        x3 = c[o + 3],
        x4 = c[o + 4],
        x5 = c[o + 5];
      const y0 = c[o + 6],
        y1 = c[o + 7],
        y2 = c[o + 8],
        y3 = c[o + 9],
        y4 = c[o + 10],
        y5 = c[o + 11];
      const x2d = 2 * x2,
        x3d = 3 * x3,
        x4d = 4 * x4,
        y2d = 2 * y2,
        y3d = 3 * y3,
        y4d = 4 * y4;
      const x3e = 6 * x3,
        x4e = 12 * x4,
        y3e = 6 * y3,
        y4e = 12 * y4,
        x4j = 24 * x4,
        y4j = 24 * y4;
      const start = segment * T;
      const last = firstPiece[segment + 1] - 1;
      for (; k < end; k++) {
        const j = k - first;
        const t = k * step;
        let w = (t - start) / T;
        w = w < 0 ? 0 : w > 1 ? 1 : w;
        const dx = x1 + w * (x2d + w * (x3d + w * (x4d + w * 5 * x5)));
        const dy = y1 + w * (y2d + w * (y3d + w * (y4d + w * 5 * y5)));
        const ddx = x2d + w * (x3e + w * (x4e + w * 20 * x5));
        const ddy = y2d + w * (y3e + w * (y4e + w * 20 * y5));
        const dddx = x3e + w * (x4j + w * 60 * x5);
        const dddy = y3e + w * (y4j + w * 60 * y5);
        const s2 = dx * dx + dy * dy;
        const f = Math.sqrt(s2);
        // s: the piece holding w (as lengthAt picks it), then the step from the last node.
        let next = piece < 0 ? firstPiece[segment] : piece;
        while (next < last && records[(next + 1) * RECORD + 3] <= w) next++;
        if (next !== piece) {
          piece = next;
          const q = piece * RECORD;
          pieceStart = records[q];
          w0 = records[q + 3];
          pieceEnd = (piece < last ? records[q + RECORD + 3] : 1) - w0;
          sum = 0;
          carry = 0;
          // The speed's value and slopes at the piece's start.
          const a = w0;
          const ax1 = x1 + a * (x2d + a * (x3d + a * (x4d + a * 5 * x5)));
          const ay1 = y1 + a * (y2d + a * (y3d + a * (y4d + a * 5 * y5)));
          const ax2 = x2d + a * (x3e + a * (x4e + a * 20 * x5));
          const ay2 = y2d + a * (y3e + a * (y4e + a * 20 * y5));
          f0 = Math.sqrt(ax1 * ax1 + ay1 * ay1);
          d0 = (ax1 * ax2 + ay1 * ay2) / f0;
          const ax3 = x3e + a * (x4j + a * 60 * x5);
          const ay3 = y3e + a * (y4j + a * 60 * y5);
          e0 = (ax2 * ax2 + ay2 * ay2 + ax1 * ax3 + ay1 * ay3 - d0 * d0) / f0;
        }
        if (w > w0 && pieceLength[piece] !== 0) {
          const inverse = 1 / f;
          const d = (dx * ddx + dy * ddy) * inverse;
          const e = (ddx * ddx + ddy * ddy + dx * dddx + dy * dddy - d * d) * inverse;
          const h = w - w0;
          // A step longer than the rule's longest (few rows a piece) is taken in equal substeps.
          const limit = 0.125 * pieceEnd;
          const parts = h <= limit ? 1 : Math.ceil(h / limit);
          let x = NaN;
          if (parts <= MAX_SUBSTEPS) {
            x = 0;
            let wa = w0,
              fa = f0,
              da = d0,
              ea = e0;
            for (let part = 1; part <= parts; part++) {
              let wb = w,
                fb = f,
                db = d,
                eb = e;
              if (part < parts) {
                wb = w0 + part * (h / parts);
                const bx1 = x1 + wb * (x2d + wb * (x3d + wb * (x4d + wb * 5 * x5)));
                const by1 = y1 + wb * (y2d + wb * (y3d + wb * (y4d + wb * 5 * y5)));
                const bx2 = x2d + wb * (x3e + wb * (x4e + wb * 20 * x5));
                const by2 = y2d + wb * (y3e + wb * (y4e + wb * 20 * y5));
                const bx3 = x3e + wb * (x4j + wb * 60 * x5);
                const by3 = y3e + wb * (y4j + wb * 60 * y5);
                fb = Math.sqrt(bx1 * bx1 + by1 * by1);
                db = (bx1 * bx2 + by1 * by2) / fb;
                eb = (bx2 * bx2 + by2 * by2 + bx1 * bx3 + by1 * by3 - db * db) / fb;
              }
              const g = wb - wa;
              const trapezoid = 0.5 * g * (fa + fb);
              const slopes = g * g * (da - db);
              const cubic = trapezoid + slopes / 12;
              let step = trapezoid + slopes / 10 + (g * g * g * (ea + eb)) / 120;
              if (!(Math.abs(step - cubic) <= AGREEMENT * step)) {
                // The rule on the two halves (one node more): its error is about 1/63 of the change.
                const m = wa + 0.5 * g;
                const mx1 = x1 + m * (x2d + m * (x3d + m * (x4d + m * 5 * x5)));
                const my1 = y1 + m * (y2d + m * (y3d + m * (y4d + m * 5 * y5)));
                const mx2 = x2d + m * (x3e + m * (x4e + m * 20 * x5));
                const my2 = y2d + m * (y3e + m * (y4e + m * 20 * y5));
                const mx3 = x3e + m * (x4j + m * 60 * x5);
                const my3 = y3e + m * (y4j + m * 60 * y5);
                const fm = Math.sqrt(mx1 * mx1 + my1 * my1);
                const dm = (mx1 * mx2 + my1 * my2) / fm;
                const em = (mx2 * mx2 + my2 * my2 + mx1 * mx3 + my1 * my3 - dm * dm) / fm;
                const g1 = m - wa;
                const g2 = wb - m;
                const halves =
                  0.5 * g1 * (fa + fm) +
                  (g1 * g1 * (da - dm)) / 10 +
                  (g1 * g1 * g1 * (ea + em)) / 120 +
                  (0.5 * g2 * (fm + fb) + (g2 * g2 * (dm - db)) / 10 + (g2 * g2 * g2 * (em + eb)) / 120);
                step = Math.abs(halves - step) <= HALVING_AGREEMENT * halves ? halves : NaN;
              }
              x += step;
              if (!(x >= 0)) break;
              wa = wb;
              fa = fb;
              da = db;
              ea = eb;
            }
          }
          if (!(x >= 0)) x = integrateAdaptively(this.f, w0, w, 0);
          // Neumaier's compensated sum: 10^7 steps would otherwise lose digits.
          const total = sum + x;
          carry += Math.abs(sum) >= Math.abs(x) ? sum - total + x : x - total + sum;
          sum = total;
          w0 = w;
          f0 = f;
          d0 = d;
          e0 = e;
        }
        const vx = dx * k1 * q1;
        const vy = dy * k1 * q1;
        const speed = Math.sqrt(vx * vx + vy * vy);
        ct[j] = t * timeScale;
        cs[j] = pieceStart + (sum + carry);
        cx[j] = x0 + w * (x1 + w * (x2 + w * (x3 + w * (x4 + w * x5))));
        cy[j] = y0 + w * (y1 + w * (y2 + w * (y3 + w * (y4 + w * y5))));
        cvx[j] = vx;
        cvy[j] = vy;
        cax[j] = ddx * k2 * q2;
        cay[j] = ddy * k2 * q2;
        cjx[j] = dddx * k3 * q3;
        cjy[j] = dddy * k3 * q3;
        cspeed[j] = speed;
        const cube = s2 * f;
        // derivatives.ts's curvatureOf; NaN where the speed is 0
        ck[j] = speed > 0 && cube > 1e-290 ? (dx * ddy - dy * ddx) / cube : NaN;
      }
    }
    Object.assign(this, { piece, pieceEnd, sum, carry, w0, f0, d0, e0 });
  }

  private fillByLength(columns: TrajectoryColumns, rows: number): void {
    const { data, timeScale, q1, q2, q3 } = this;
    const { t: ct, s: cs, x: cx, y: cy, vx: cvx, vy: cvy, ax: cax, ay: cay, jx: cjx, jy: cjy } = columns;
    const cspeed = columns.speed;
    const ck = columns.curvature;
    const c = data.coef;
    const T = data.stepSize;
    const period = data.count * T;
    const m = this.options.count;
    const { records, grid, length: L } = data.arcLength;
    const cells = grid.length;
    const gridScale = L > 0 ? cells / L : 0;
    const k1 = 1 / T;
    const k2 = 1 / (T * T);
    const k3 = 1 / (T * T * T);
    const lastT = period * (1 - Number.EPSILON);
    // The current segment (by its coefficients' offset), its polynomials and derivatives'.
    let o = -1;
    let start = 0;
    let x0 = 0,
      x1 = 0,
      x2 = 0,
      x3 = 0,
      x4 = 0,
      x5 = 0,
      y0 = 0,
      y1 = 0,
      y2 = 0,
      y3 = 0,
      y4 = 0,
      y5 = 0;
    let x2d = 0,
      x3d = 0,
      x4d = 0,
      y2d = 0,
      y3d = 0,
      y4d = 0,
      x3e = 0,
      x4e = 0,
      y3e = 0,
      y4e = 0,
      x4j = 0,
      y4j = 0;
    const first = this.row;
    for (let j = 0; j < rows; j++) {
      const k = first + j;
      // locate and timeAtLength, for s already in [0, L).
      const s = (k * L) / m;
      let w = 0;
      let offset = 0;
      if (L > 0) {
        let cell = Math.floor(s * gridScale);
        if (cell >= cells) cell = cells - 1;
        let r = grid[cell];
        while (records[r + RECORD] <= s) r += RECORD;
        const x = (s - records[r]) * records[r + 1];
        w = records[r + 10];
        w = w * x + records[r + 9];
        w = w * x + records[r + 8];
        w = w * x + records[r + 7];
        w = w * x + records[r + 6];
        w = w * x + records[r + 5];
        w = w * x + records[r + 4];
        w = w * x + records[r + 3];
        w = w < 0 ? 0 : w > 1 ? 1 : w;
        offset = records[r + 2];
      }
      if (offset !== o) {
        o = offset;
        start = (o / SEGMENT_STRIDE) * T;
        x0 = c[o];
        x1 = c[o + 1];
        x2 = c[o + 2];
        x3 = c[o + 3];
        x4 = c[o + 4];
        x5 = c[o + 5];
        y0 = c[o + 6];
        y1 = c[o + 7];
        y2 = c[o + 8];
        y3 = c[o + 9];
        y4 = c[o + 10];
        y5 = c[o + 11];
        x2d = 2 * x2;
        x3d = 3 * x3;
        x4d = 4 * x4;
        y2d = 2 * y2;
        y3d = 3 * y3;
        y4d = 4 * y4;
        x3e = 6 * x3;
        x4e = 12 * x4;
        y3e = 6 * y3;
        y4e = 12 * y4;
        x4j = 24 * x4;
        y4j = 24 * y4;
      }
      const u = start + w * T;
      const dx = x1 + w * (x2d + w * (x3d + w * (x4d + w * 5 * x5)));
      const dy = y1 + w * (y2d + w * (y3d + w * (y4d + w * 5 * y5)));
      const ddx = x2d + w * (x3e + w * (x4e + w * 20 * x5));
      const ddy = y2d + w * (y3e + w * (y4e + w * 20 * y5));
      const vx = dx * k1 * q1;
      const vy = dy * k1 * q1;
      const speed = Math.sqrt(vx * vx + vy * vy);
      ct[j] = (u < period ? u : lastT) * timeScale;
      cs[j] = s;
      cx[j] = x0 + w * (x1 + w * (x2 + w * (x3 + w * (x4 + w * x5))));
      cy[j] = y0 + w * (y1 + w * (y2 + w * (y3 + w * (y4 + w * y5))));
      cvx[j] = vx;
      cvy[j] = vy;
      cax[j] = ddx * k2 * q2;
      cay[j] = ddy * k2 * q2;
      cjx[j] = (x3e + w * (x4j + w * 60 * x5)) * k3 * q3;
      cjy[j] = (y3e + w * (y4j + w * 60 * y5)) * k3 * q3;
      cspeed[j] = speed;
      const s2 = dx * dx + dy * dy;
      const cube = s2 * Math.sqrt(s2);
      // derivatives.ts's curvatureOf; NaN where the speed is 0
      ck[j] = speed > 0 && cube > 1e-290 ? (dx * ddy - dy * ddx) / cube : NaN;
    }
  }
}
