// Reading a retimed lap's spans (spans.ts) at an arc length or at a retimed time: the speed,
// the time, the length, and where on the curve (segment, w) that is. Shared by the profile
// object (profile.ts) and the table's rows (retimedSampler.ts), which pass a span index they
// already hold so that rows in order cost no search.

import { lengthAt, locate, type SegmentTime } from "../arcLength/table.ts";
import type { ContourData } from "../contour/contourData.ts";
import { curvatureAtSegment } from "../contour/derivatives.ts";
import { NODE_STRIDE, nodeAt, nodeValue } from "./ellipseOde.ts";
import { bracketRoot } from "./geometry.ts";
import { panelIntegral } from "./lateralPanels.ts";
import type { CheckedLimits } from "./limits.ts";
import { lateralRateAt } from "./rowGeometry.ts";
import { BRAKING, LATERAL, PANEL_STRIDE, THROTTLE, TOP_SPEED, type Spans } from "./spans.ts";

export class ProfileReader {
  /** Set by place() and lengthAtTime(): where on the curve. */
  readonly at: SegmentTime = { segment: 0, w: 0 };
  /** Set by lengthAtTime(): the arc length reached. */
  s = 0;
  /** Friction ellipse: throttle and braking spans carry nodes (ellipseOde.ts), not lines in u. */
  readonly ellipse: boolean;

  constructor(
    readonly data: ContourData,
    readonly limits: CheckedLimits,
    readonly spans: Spans,
  ) {
    this.ellipse = limits.grip === "ellipse";
  }

  /** Whether span k is an ellipse pass's, read from its nodes. */
  private hasNodes(k: number): boolean {
    const kind = this.spans.kind[k];
    return this.ellipse && (kind === THROTTLE || kind === BRAKING);
  }

  /** u (which = 1) or the time from the span's start (which = 3) at w of node span k. */
  nodeValueAt(k: number, w: number, which: 1 | 3): number {
    const { panels, firstPanel, panelCount } = this.spans;
    return nodeValue(panels, nodeAt(panels, firstPanel[k], panelCount[k], w), w, which);
  }

  /** (segment, w) at arc length s in span k: the table's inverse, kept inside the span. */
  place(k: number, s: number): void {
    const { spans, at } = this;
    locate(this.data.arcLength, s, at);
    const segment = spans.segment[k];
    if (at.segment !== segment) {
      // s at the span's very end or start, rounded into the next segment: the span's own end.
      at.w = s <= 0.5 * (spans.s0[k] + spans.s1[k]) ? spans.w0[k] : spans.w1[k];
      at.segment = segment;
    }
    if (at.w < spans.w0[k]) at.w = spans.w0[k];
    else if (at.w > spans.w1[k]) at.w = spans.w1[k];
  }

  /** u = v² at arc length s of span k, at the place place() found. */
  squaredSpeed(k: number, s: number): number {
    const { spans, limits } = this;
    const kind = spans.kind[k];
    const vmax2 = limits.vmax * limits.vmax;
    let u: number;
    if (kind === TOP_SPEED) {
      // A stall on a straight stretch (|κ| = 0 either side, the tangent reversing): v = 0 there.
      const c = curvatureAtSegment(this.data, this.at.segment, this.at.w);
      return c === c ? vmax2 : 0;
    }
    if (this.hasNodes(k)) u = this.nodeValueAt(k, this.at.w, 1);
    else if (kind === LATERAL) {
      const c = curvatureAtSegment(this.data, this.at.segment, this.at.w);
      u = c === c ? limits.alat / Math.abs(c) : 0;
    } else if (kind === THROTTLE) u = spans.u0[k] + 2 * limits.along * (s - spans.s0[k]);
    else {
      // Without an along limit a braking span can start at a stall at full speed (the speed leaves
      // the stall at once): at the stall itself v = 0, as the format says, not the speed beside it.
      if (s === spans.s0[k] && !(limits.along < Infinity)) {
        const c = curvatureAtSegment(this.data, this.at.segment, this.at.w);
        if (c !== c) return 0;
      }
      u = spans.u0[k] - 2 * limits.adec * (s - spans.s0[k]);
    }
    return u < 0 ? 0 : u > vmax2 ? vmax2 : u;
  }

  /** The panel of lateral span k holding w. */
  panelAtW(k: number, w: number): number {
    const { panels } = this.spans;
    let o = this.spans.firstPanel[k];
    const end = o + this.spans.panelCount[k] * PANEL_STRIDE;
    while (o + PANEL_STRIDE < end && panels[o + PANEL_STRIDE] <= w) o += PANEL_STRIDE;
    return o;
  }

  /** Retimed time at arc length s of span k (place() called), given its speed v there. */
  timeAt(k: number, s: number, v: number): number {
    const { spans } = this;
    const kind = spans.kind[k];
    const ds = s - spans.s0[k];
    if (kind === TOP_SPEED) return spans.t0[k] + ds / this.limits.vmax;
    if (this.hasNodes(k)) return spans.t0[k] + this.nodeValueAt(k, this.at.w, 3);
    if (kind === LATERAL) {
      const o = this.panelAtW(k, this.at.w);
      // The integral from the panel's start is ≥ 0; its rounding must not put t before the span.
      return spans.t0[k] + spans.panels[o + 2] + Math.max(0, panelIntegral(spans.panels, o, this.at.w, 0));
    }
    const sum = Math.sqrt(spans.u0[k]) + v;
    return spans.t0[k] + (sum > 0 ? (2 * ds) / sum : 0);
  }

  /** Arc length at retimed time t of span k into this.s, the place into this.at; returns v. */
  lengthAtTime(k: number, t: number): number {
    const { spans, limits } = this;
    const kind = spans.kind[k];
    const dt = t - spans.t0[k];
    const s0 = spans.s0[k];
    if (kind === LATERAL) return this.lateralAtTime(k, dt);
    if (this.hasNodes(k)) return this.nodesAtTime(k, dt);
    let s: number;
    let v: number;
    if (kind === TOP_SPEED) {
      v = limits.vmax;
      s = s0 + v * dt;
    } else if (kind === THROTTLE) {
      const v0 = Math.sqrt(spans.u0[k]);
      v = v0 + limits.along * dt;
      s = s0 + 0.5 * (v0 + v) * dt;
    } else {
      const v0 = Math.sqrt(spans.u0[k]);
      v = Math.max(0, v0 - limits.adec * dt);
      s = s0 + 0.5 * (v0 + v) * dt;
    }
    if (s > spans.s1[k]) s = spans.s1[k];
    this.s = s;
    this.place(k, s);
    // At a stall a braking span starts at (no along limit), v = 0, as squaredSpeed says.
    if (kind === BRAKING && s === s0 && !(limits.along < Infinity)) return Math.sqrt(this.squaredSpeed(k, s));
    return v;
  }

  /** lengthAtTime on a span with nodes: the node interval by time, then its cubic's root. */
  private nodesAtTime(k: number, dt: number): number {
    const { spans, data } = this;
    const { panels } = spans;
    const o = spans.firstPanel[k];
    let lo = 0;
    let hi = spans.panelCount[k] - 2;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (panels[o + mid * NODE_STRIDE + 3] <= dt) lo = mid;
      else hi = mid - 1;
    }
    const p = o + lo * NODE_STRIDE;
    const a = panels[p];
    const b = panels[p + NODE_STRIDE];
    const f = (w: number) => nodeValue(panels, p, w, 3) - dt;
    const fa = f(a);
    const fb = f(b);
    const w = fa >= 0 ? a : fb <= 0 ? b : bracketRoot(f, a, b, fa, fb);
    const segment = spans.segment[k];
    this.at.segment = segment;
    this.at.w = w;
    const last = segment === data.count - 1 && w === 1;
    const s = last ? data.arcLength.length : lengthAt(data.arcLength, data.coef, segment, w);
    this.s = s < spans.s0[k] ? spans.s0[k] : s > spans.s1[k] ? spans.s1[k] : s;
    return Math.sqrt(this.squaredSpeed(k, this.s));
  }

  /** lengthAtTime on a lateral span: Newton on the panel's time, kept in its bracket. */
  private lateralAtTime(k: number, dt: number): number {
    const { spans, data, limits } = this;
    const { panels } = spans;
    let o = spans.firstPanel[k];
    const end = o + spans.panelCount[k] * PANEL_STRIDE;
    while (o + PANEL_STRIDE < end && panels[o + PANEL_STRIDE + 2] <= dt) o += PANEL_STRIDE;
    const segment = spans.segment[k];
    let a = panels[o];
    let b = panels[o + 1];
    const target = dt - panels[o + 2];
    const total = panelIntegral(panels, o, b, 0);
    let w = total > 0 ? a + (b - a) * Math.min(1, Math.max(0, target / total)) : a;
    for (let i = 0; i < 60; i++) {
      const f = panelIntegral(panels, o, w, 0) - target;
      if (f === 0) break;
      if (f < 0) a = w;
      else b = w;
      const rate = lateralRateAt(data.coef, segment, w, limits.alat);
      let next = rate > 0 ? w - f / rate : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (Math.abs(next - w) <= 2 * Number.EPSILON * Math.max(1e-300, Math.abs(w)) || !(b > a)) {
        w = next;
        break;
      }
      w = next;
    }
    this.at.segment = segment;
    this.at.w = w;
    // Kept in the span, as nodesAtTime keeps its s: the antiderivative's rounding at the panel's
    // start once gave s = −2.6e-14 in a table's first row.
    const s = panels[o + 3] + panelIntegral(panels, o, w, 1);
    this.s = s < spans.s0[k] ? spans.s0[k] : s > spans.s1[k] ? spans.s1[k] : s;
    return Math.sqrt(this.squaredSpeed(k, this.s));
  }
}
