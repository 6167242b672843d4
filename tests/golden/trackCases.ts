// The tracks frozen by tracks-v1.json (docs/tracks.md): widths, gaps, curvature caps, n from 3 to
// 30, step sizes and bounds of several shapes, so that any change to the track rule, the
// validity tests or their order shows up as a different attempt or different bits.
import type { ContourParams, TrackOptions } from "../../src/core/index.ts";

export interface TrackCase {
  readonly seed: string;
  readonly params: Partial<ContourParams>;
  readonly options: TrackOptions;
}

const wide = { minX: -500, maxX: 500, minY: -200, maxY: 200 };
const tall = { minX: 0, maxX: 300, minY: 0, maxY: 900 };
const small = { minX: 0, maxX: 10, minY: 0, maxY: 10 };

export const TRACK_CASES: readonly TrackCase[] = [
  { seed: "alpha", params: {}, options: { width: 20, gap: 10 } },
  { seed: "beta", params: {}, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 3 }, options: { width: 20 } },
  { seed: "misty-heron-42", params: { viaPointCount: 4 }, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 6 }, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 8 }, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 10 }, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 12 }, options: { width: 20, gap: 10 } },
  { seed: "misty-heron-42", params: { viaPointCount: 16 }, options: { width: 10, gap: 5 } },
  { seed: "misty-heron-42", params: { viaPointCount: 20 }, options: { width: 8 } },
  { seed: "misty-heron-42", params: { viaPointCount: 30 }, options: { width: 4, gap: 2 } },
  { seed: "gamma", params: { viaPointCount: 7 }, options: { width: 5 } },
  { seed: "gamma", params: { viaPointCount: 7 }, options: { width: 40, gap: 30 } },
  { seed: "gamma", params: { viaPointCount: 7 }, options: { width: 60, gap: 0 } },
  { seed: "gamma", params: { viaPointCount: 5 }, options: { width: 100, gap: 50 } },
  { seed: "delta", params: { viaPointCount: 8 }, options: { width: 20, gap: 10, kmax: 0.05 } },
  { seed: "delta", params: { viaPointCount: 8 }, options: { width: 20, kmax: 0.02 } },
  { seed: "delta", params: { viaPointCount: 9, stepSize: 1 }, options: { width: 20, gap: 10 } },
  { seed: "delta", params: { viaPointCount: 9, stepSize: 0.25 }, options: { width: 15 } },
  { seed: "epsilon", params: { viaPointCount: 8, ...wide }, options: { width: 20, gap: 10 } },
  { seed: "epsilon", params: { viaPointCount: 12, ...wide }, options: { width: 12, gap: 6 } },
  { seed: "zeta", params: { viaPointCount: 6, ...tall }, options: { width: 20, gap: 10 } },
  { seed: "zeta", params: { viaPointCount: 10, ...tall }, options: { width: 10 } },
  { seed: "eta", params: { viaPointCount: 5, ...small }, options: { width: 0.5, gap: 0.2 } },
  { seed: "eta", params: { viaPointCount: 8, ...small }, options: { width: 0.25, kmax: 5 } },
  { seed: "theta", params: { viaPointCount: 6, randPointCount: 50 }, options: { width: 25, gap: 25 } },
  { seed: "iota", params: { viaPointCount: 11 }, options: { width: 30, gap: 20 } },
  { seed: "kappa", params: { viaPointCount: 4, velThresh: 1, accThresh: 1 }, options: { width: 20, gap: 10 } },
  { seed: "lambda", params: { viaPointCount: 20 }, options: { width: 20, gap: 10 } },
  { seed: "mu", params: { viaPointCount: 12 }, options: { width: 50, gap: 10 } },
  { seed: "nu", params: { viaPointCount: 8 }, options: { width: 100, gap: 10 } },
];
