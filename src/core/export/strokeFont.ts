// A tiny single-stroke font for plot sheets' labels. A pen plotter draws the outline of an
// ordinary font's glyph (twice, for a filled look) and a label from it comes out thick and
// blotched; here each glyph is a few open polylines drawn once, after the Hershey fonts' idea,
// drawn by hand on a small grid: x from 0 to 4, y downward from the cap line (0) to the baseline
// (6), lowercase letters from the x-height (2), descenders to 8. The characters a label needs:
// a seed's letters, digits and punctuation; anything else is drawn as "?".

/** Each glyph: strokes separated by "|", points by " ", a point as "x,y" in grid units. */
const GLYPHS: Readonly<Record<string, string>> = {
  a: "4,2 4,6|4,5 3,6 1,6 0,5 0,3 1,2 3,2 4,3",
  b: "0,0 0,6|0,3 1,2 3,2 4,3 4,5 3,6 1,6 0,5",
  c: "4,3 3,2 1,2 0,3 0,5 1,6 3,6 4,5",
  d: "4,0 4,6|4,3 3,2 1,2 0,3 0,5 1,6 3,6 4,5",
  e: "0,4 4,4 4,3 3,2 1,2 0,3 0,5 1,6 3,6 4,5",
  f: "3,0 2,0 1,1 1,6|0,2 3,2",
  g: "4,2 4,7 3,8 1,8 0,7|4,3 3,2 1,2 0,3 0,4 1,5 3,5 4,4",
  h: "0,0 0,6|0,3 1,2 3,2 4,3 4,6",
  i: "0.5,2 0.5,6|0.5,0.4 0.5,0.9",
  j: "2,2 2,7 1,8 0,8|2,0.4 2,0.9",
  k: "0,0 0,6|4,2 0,5|1.5,4 4,6",
  l: "0.5,0 0.5,5 1.5,6",
  m: "0,2 0,6|0,3 1,2 2,3 2,6|2,3 3,2 4,3 4,6",
  n: "0,2 0,6|0,3 1,2 3,2 4,3 4,6",
  o: "1,2 3,2 4,3 4,5 3,6 1,6 0,5 0,3 1,2",
  p: "0,2 0,8|0,3 1,2 3,2 4,3 4,5 3,6 1,6 0,5",
  q: "4,2 4,8|4,3 3,2 1,2 0,3 0,5 1,6 3,6 4,5",
  r: "0,2 0,6|0,4 2,2 3.5,2",
  s: "4,3 3,2 1,2 0,3 1,4 3,4 4,5 3,6 1,6 0,5",
  t: "1,0 1,5 2,6 3,6|0,2 3,2",
  u: "0,2 0,5 1,6 3,6 4,5|4,2 4,6",
  v: "0,2 2,6 4,2",
  w: "0,2 1,6 2,3 3,6 4,2",
  x: "0,2 4,6|4,2 0,6",
  y: "0,2 2,6|4,2 1,8 0,8",
  z: "0,2 4,2 0,6 4,6",
  A: "0,6 2,0 4,6|0.7,4 3.3,4",
  B: "0,3 3,3 4,4 4,5 3,6 0,6 0,0 3,0 4,1 4,2 3,3",
  C: "4,1 3,0 1,0 0,1 0,5 1,6 3,6 4,5",
  D: "0,0 0,6 2,6 4,4 4,2 2,0 0,0",
  E: "4,0 0,0 0,6 4,6|0,3 3,3",
  F: "4,0 0,0 0,6|0,3 3,3",
  G: "4,1 3,0 1,0 0,1 0,5 1,6 3,6 4,5 4,3 2,3",
  H: "0,0 0,6|4,0 4,6|0,3 4,3",
  I: "0,0 2,0|1,0 1,6|0,6 2,6",
  J: "4,0 4,5 3,6 1,6 0,5",
  K: "0,0 0,6|4,0 0,4|1.3,3 4,6",
  L: "0,0 0,6 4,6",
  M: "0,6 0,0 2,4 4,0 4,6",
  N: "0,6 0,0 4,6 4,0",
  O: "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0",
  P: "0,6 0,0 3,0 4,1 4,2 3,3 0,3",
  Q: "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0|2.5,4.5 4,6",
  R: "0,6 0,0 3,0 4,1 4,2 3,3 0,3|2,3 4,6",
  S: "4,1 3,0 1,0 0,1 0,2 1,3 3,3 4,4 4,5 3,6 1,6 0,5",
  T: "0,0 4,0|2,0 2,6",
  U: "0,0 0,5 1,6 3,6 4,5 4,0",
  V: "0,0 2,6 4,0",
  W: "0,0 1,6 2,2 3,6 4,0",
  X: "0,0 4,6|4,0 0,6",
  Y: "0,0 2,3 4,0|2,3 2,6",
  Z: "0,0 4,0 0,6 4,6",
  "0": "1,0 3,0 4,1 4,5 3,6 1,6 0,5 0,1 1,0",
  "1": "0,1 1,0 1,6|0,6 2,6",
  "2": "0,1 1,0 3,0 4,1 4,2 0,6 4,6",
  "3": "0,1 1,0 3,0 4,1 4,2 3,3 1,3|3,3 4,4 4,5 3,6 1,6 0,5",
  "4": "3,6 3,0 0,4 4,4",
  "5": "4,0 0,0 0,3 3,3 4,4 4,5 3,6 1,6 0,5",
  "6": "3,0 1,0 0,1 0,5 1,6 3,6 4,5 4,4 3,3 1,3 0,4",
  "7": "0,0 4,0 1,6",
  "8": "1,0 3,0 4,1 4,2 3,3 1,3 0,2 0,1 1,0|1,3 0,4 0,5 1,6 3,6 4,5 4,4 3,3",
  "9": "4,2 3,3 1,3 0,2 0,1 1,0 3,0 4,1 4,5 3,6 1,6",
  "-": "0,4 3,4",
  _: "0,6 4,6",
  ".": "0.3,5.5 0.3,6",
  ",": "0.6,5.5 0.6,6 0,7",
  ":": "0.3,2 0.3,2.5|0.3,5.5 0.3,6",
  "/": "0,6 3,0",
  "+": "0,4 4,4|2,2 2,6",
  "=": "0,3 4,3|0,5 4,5",
  "(": "2,0 1,1 1,5 2,6",
  ")": "0,0 1,1 1,5 0,6",
  "'": "0.3,0 0.3,1.5",
  "!": "0.3,0 0.3,4.5|0.3,5.5 0.3,6",
  "?": "0,1 1,0 3,0 4,1 4,2 2,3.5 2,4.5|2,5.5 2,6",
};

/** Grid units between glyphs, and the advance of a space. */
const SPACING = 1.2;
const SPACE = 3;
/** Grid units from the cap line to the lowest descender: a label line's height. */
export const LINE_UNITS = 8;
/** Grid units from the cap line to the baseline. */
export const CAP_UNITS = 6;

interface Glyph {
  readonly strokes: readonly (readonly number[])[];
  readonly advance: number;
}

const parsed = new Map<string, Glyph>();

function glyph(char: string): Glyph | null {
  if (char === " ") return { strokes: [], advance: SPACE };
  const known = parsed.get(char);
  if (known !== undefined) return known;
  const text = Object.hasOwn(GLYPHS, char) ? GLYPHS[char] : null;
  if (text === null) return null;
  let right = 0;
  const strokes = text.split("|").map((stroke) =>
    stroke.split(" ").flatMap((point) => {
      const [x, y] = point.split(",").map(Number);
      right = Math.max(right, x);
      return [x, y];
    }),
  );
  const made = { strokes, advance: right + SPACING };
  parsed.set(char, made);
  return made;
}

/** Whether the font has a glyph of its own for `char` (else a label shows "?"). */
export function hasGlyph(char: string): boolean {
  return char === " " || Object.hasOwn(GLYPHS, char);
}

/** A label's strokes in grid units from its top left corner, and its width. */
export interface StrokeText {
  /** Each stroke an open polyline: x, y, x, y, … in grid units (y downward). */
  readonly strokes: number[][];
  readonly width: number;
}

/** `text` in the single-stroke font, characters it lacks as "?". */
export function strokeText(text: string): StrokeText {
  const strokes: number[][] = [];
  let x = 0;
  for (const char of text) {
    const g = glyph(char) ?? glyph("?")!;
    for (const stroke of g.strokes) strokes.push(stroke.map((v, k) => (k % 2 === 0 ? v + x : v)));
    x += g.advance;
  }
  return { strokes, width: Math.max(0, x - SPACING) };
}
