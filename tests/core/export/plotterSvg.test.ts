// toSVG's plotter output (size, orientation, margin, fit or scale, seam, layer), and its screen
// output without those options, byte for byte as before they existed.

import { createHash } from "node:crypto";
import { describe, expect, it } from "vitest";
import { generate, toSVG, type SVGOptions } from "../../../src/core/index.ts";

const g = generate({ viaPointCount: 6 }, "plotter");

function attribute(svg: string, name: string): string {
  return svg.match(new RegExp(`<svg [^>]*\\b${name}="([^"]+)"`))![1];
}

/** The path's points in page mm, in order (M and L), and whether it ends in Z. */
function pathPoints(svg: string): { points: [number, number][]; closed: boolean } {
  const d = svg.match(/<path d="([^"]+)"/)![1];
  const points = [...d.matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)].map(
    (m) => [Number(m[1]), Number(m[2])] as [number, number],
  );
  return { points, closed: d.endsWith("Z") };
}

describe("toSVG for a plotter", () => {
  it("sizes the page in mm with a viewBox in mm, turned as asked", () => {
    for (const [size, orientation, w, h] of [
      ["A4", undefined, 210, 297],
      ["A4", "landscape", 297, 210],
      ["A3", "portrait", 297, 420],
      ["A5", "landscape", 210, 148],
      ["Letter", undefined, 215.9, 279.4],
      ["Legal", "landscape", 355.6, 215.9],
      [{ width: 8, height: 10, unit: "in" }, undefined, 203.2, 254],
      [{ width: 300, height: 200, unit: "mm" }, "portrait", 200, 300],
    ] as const) {
      const svg = toSVG(g.contour, { size, orientation } as SVGOptions);
      expect(attribute(svg, "width")).toBe(`${w}mm`);
      expect(attribute(svg, "height")).toBe(`${h}mm`);
      expect(attribute(svg, "viewBox")).toBe(`0 0 ${w} ${h}`);
    }
  });

  it("draws one closed path, no fill, the pen width in mm, in an Inkscape layer", () => {
    const svg = toSVG(g.contour, { size: "A4", strokeWidth: 0.5, layer: 'Pen 1 & "fine"' });
    expect(svg.match(/<path /g)).toHaveLength(1);
    expect(svg).toMatch(/<path d="M[^"]+Z" fill="none" stroke="black" stroke-width="0.5"/);
    expect(svg).toMatch(/xmlns:inkscape="http:\/\/www\.inkscape\.org\/namespaces\/inkscape"/);
    expect(svg).toMatch(/<g inkscape:groupmode="layer" inkscape:label="Pen 1 &amp; &quot;fine&quot;" id="layer1">/);
    expect(svg).not.toMatch(/<rect|<circle|vector-effect/);
    expect(pathPoints(svg).closed).toBe(true);
  });

  it("fits the loop inside the margin, centred, y flipped, within the tolerance in mm", () => {
    const margin = 15;
    const svg = toSVG(g.contour, { size: "A4", orientation: "landscape", margin, tolerance: 0.02 });
    const { points } = pathPoints(svg);
    const xs = points.map((p) => p[0]);
    const ys = points.map((p) => p[1]);
    const [minX, maxX, minY, maxY] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    expect(minX).toBeGreaterThanOrEqual(margin - 0.0005);
    expect(maxX).toBeLessThanOrEqual(297 - margin + 0.0005);
    expect(minY).toBeGreaterThanOrEqual(margin - 0.0005);
    expect(maxY).toBeLessThanOrEqual(210 - margin + 0.0005);
    // One side touches the margin (to the tolerance) and the other is centred.
    const touches = Math.abs(minX - margin) < 0.05 || Math.abs(minY - margin) < 0.05;
    expect(touches).toBe(true);
    expect((minX + maxX) / 2).toBeCloseTo(297 / 2, 1);
    expect((minY + maxY) / 2).toBeCloseTo(210 / 2, 1);
    // y flipped: the highest point of the loop is nearest the top of the page.
    const b = g.contour.bounds;
    const top = g.contour.viaPoints.reduce((p, q) => (q.y > p.y ? q : p));
    const k = Math.min((297 - 2 * margin) / (b.maxX - b.minX), (210 - 2 * margin) / (b.maxY - b.minY));
    const expectedY = (210 - (b.maxY - b.minY) * k) / 2 + (b.maxY - top.y) * k;
    const nearest = Math.min(
      ...points.map((p) =>
        Math.hypot(p[1] - expectedY, p[0] - ((297 - (b.maxX - b.minX) * k) / 2 + (top.x - b.minX) * k)),
      ),
    );
    expect(nearest).toBeLessThan(0.05 + 5 * 0.02);
  });

  it("draws at a given scale from the margin's corner, and refuses one that does not fit", () => {
    const b = g.contour.bounds;
    const scale = Math.max(b.maxX - b.minX, b.maxY - b.minY) / 100; // the loop 100 mm across
    const { points } = pathPoints(toSVG(g.contour, { size: "A4", margin: 10, scale }));
    expect(Math.min(...points.map((p) => p[0]))).toBeCloseTo(10, 1);
    expect(Math.min(...points.map((p) => p[1]))).toBeCloseTo(10, 1);
    expect(Math.max(...points.map((p) => p[0])) - 10).toBeCloseTo((b.maxX - b.minX) / scale, 1);
    expect(() => toSVG(g.contour, { size: "A5", scale: scale / 10 })).toThrow(/at scale .* more than the/);
  });

  it("starts the path at the seam (an arc length), drawing the same loop", () => {
    const plain = pathPoints(toSVG(g.contour, { size: "A4" })).points;
    const s = 0.37 * g.contour.length;
    const seamed = pathPoints(toSVG(g.contour, { size: "A4", seam: s })).points;
    // The first point is the loop's point at s, on the page.
    const b = g.contour.bounds;
    const k = Math.min(190 / (b.maxX - b.minX), 277 / (b.maxY - b.minY));
    const p = g.contour.pointAtLength(s);
    const left = 10 + (190 - (b.maxX - b.minX) * k) / 2;
    const top = 10 + (277 - (b.maxY - b.minY) * k) / 2;
    expect(seamed[0][0]).toBeCloseTo(left + (p.x - b.minX) * k, 2);
    expect(seamed[0][1]).toBeCloseTo(top + (b.maxY - p.y) * k, 2);
    expect(seamed[0]).not.toEqual(plain[0]);
    // Every other point is one of the plain path's, in the same cyclic order.
    const rest = seamed.slice(1);
    const start = plain.findIndex((q) => q[0] === rest[0][0] && q[1] === rest[0][1]);
    expect(start).toBeGreaterThan(0);
    rest.forEach((q, j) => expect(q).toEqual(plain[(start + j) % plain.length]));
    expect(rest.length).toBe(plain.length);
    // A seam at a whole lap is the seam at 0.
    expect(pathPoints(toSVG(g.contour, { size: "A4", seam: g.contour.length })).points[0]).toEqual(plain[0]);
  });

  it("checks its options, naming the option, the value and the range", () => {
    expect(() => toSVG(g.contour, { size: "B5" as never })).toThrow(/size must be one of A3, A4, A5, Letter, Legal/);
    expect(() => toSVG(g.contour, { size: { width: 10, height: 10, unit: "cm" as never } })).toThrow(/size.unit/);
    expect(() => toSVG(g.contour, { size: { width: -1, height: 10, unit: "mm" } })).toThrow(RangeError);
    expect(() => toSVG(g.contour, { size: "A4", orientation: "sideways" as never })).toThrow(/orientation/);
    expect(() => toSVG(g.contour, { size: "A4", margin: 105 })).toThrow(/margin must be .* below 105/);
    expect(() => toSVG(g.contour, { size: "A4", fit: true, scale: 2 })).toThrow(/fit and scale/);
    expect(() => toSVG(g.contour, { size: "A4", strokeWidth: 0 })).toThrow(/strokeWidth/);
    expect(() => toSVG(g.contour, { size: "A4", tolerance: 0 })).toThrow(/tolerance must be a number of mm/);
    expect(() => toSVG(g.contour, { size: "A4", seam: NaN })).toThrow(/seam/);
    expect(() => toSVG(g.contour, { size: "A4", showViaPoints: true })).toThrow(/showViaPoints is not drawn/);
    expect(() => toSVG(g.contour, { seam: 3 })).toThrow(/seam needs size/);
    expect(() => toSVG(g.contour, { margin: 3 })).toThrow(TypeError);
  });

  it("draws a contour of length 0 as a point in the middle of the page", () => {
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still");
    const svg = toSVG(still.contour, { size: "A4" });
    expect(svg).not.toMatch(/NaN|Infinity/);
    expect(pathPoints(svg).points[0]).toEqual([105, 148.5]);
  });
});

describe("toSVG without the plotter options", () => {
  it("writes what it wrote before they existed, to the byte", () => {
    // SHA-256 of the output of the release before them (commit 58e7ded), for the same calls.
    const hash = (text: string) => createHash("sha256").update(text).digest("hex");
    const cases: [SVGOptions, string][] = [
      [{}, "svg"],
      [{ showViaPoints: true }, "svg-2"],
      [{ tolerance: 0.5, width: 300, stroke: "black", background: "#fff" }, "svg-3"],
    ];
    const got = cases.map(([options, seed]) => {
      const r = generate({ viaPointCount: 5, randPointCount: 4 }, seed);
      return hash(toSVG(r.contour, { ...options, randomPoints: seed === "svg-2" ? r.randomPoints : undefined }));
    });
    const still = generate({ minX: 5, maxX: 5, minY: 7, maxY: 7, velThresh: 0, accThresh: 0 }, "still");
    got.push(hash(toSVG(still.contour)));
    expect(got).toEqual([
      "7632bfb39c84600bb2c75e36bc290010145133c58c3bc206dc82e195e451db15",
      "b4a4f67f2b265b60b9b3c5a19d70efaa2b6e41415a2441536872f3dfe04a505d",
      "56eb86e8296a390126c6af9c3cfa4c4c9b342e1ef8d0540ac43bac8ce25836f3",
      "fbca8d6d0df8a8ce4da39cb366e9f9976f5dd1f2aa7dc3740d3b9db53b65d487",
    ]);
  });
});
