// What the JavaScript core gives, for the Python package's cross-language tests
// (python/tests/test_cross_language.py): random share queries across the whole parameter ranges
// with their parseQuery reading, Export JSON and (for a subset) trajectory CSV; npm seedrandom's
// first doubles for many seeds; String(x) and toFixed for many doubles. One JSON document a line.
// Run from the repository's root: npx tsx python/tests/node/crosscheck.ts OUT.jsonl [queries] [seeds]

import { createHash } from "node:crypto";
import { createWriteStream } from "node:fs";
import seedrandom from "seedrandom";
import { generate, parseQuery, toJSON, toQuery, toTrajectoryCSV } from "../../../src/core/index.ts";

const [out, queryArg, seedArg] = process.argv.slice(2);
if (out === undefined) throw new Error("usage: crosscheck.ts OUT.jsonl [queries] [seeds]");
const QUERIES = Number(queryArg ?? 2000);
const SEEDS = Number(seedArg ?? 10000);
const stream = createWriteStream(out);
const write = (record: object) => stream.write(`${JSON.stringify(record)}\n`);
/** SHA-256 of the text's UTF-8 bytes: the same bytes give the same digest. */
const digest = (text: string) => createHash("sha256").update(text, "utf8").digest("hex");

const rng = seedrandom("quintic-loops python crosscheck v1");
const uniform = (lo: number, hi: number) => lo + rng() * (hi - lo);
const int = (lo: number, hi: number) => lo + Math.floor(rng() * (hi - lo + 1));
const pick = <T>(items: readonly T[]): T => items[int(0, items.length - 1)];
const chance = (p: number) => rng() < p;

// -- seeds ---------------------------------------------------------------------------------------
const WORDS = ["misty-heron-42", "alpha", "track", "loop-7", "Grüße, 世界 😀", "seed with spaces & symbols ?=#"];
const ASTRAL = ["😀", "🎉", "𝔘", "𠀋", "🧪", "👩‍🔬", "🏳️‍🌈", "𝕏"];
const BMP = () => {
  for (;;) {
    const c = int(1, 0xfffd);
    if (c < 0xd800 || c > 0xdfff) return String.fromCharCode(c);
  }
};
function randomText(codePoints: number): string {
  let s = "";
  for (let k = 0; k < codePoints; k++) {
    const kind = rng();
    s +=
      kind < 0.5
        ? String.fromCharCode(int(32, 126))
        : kind < 0.7
          ? BMP()
          : kind < 0.85
            ? pick(ASTRAL)[Symbol.iterator]().next().value!
            : kind < 0.9
              ? "\u0000"
              : String.fromCharCode(int(0, 31));
  }
  return s;
}
function numericLooking(): string {
  return pick([
    String(int(0, 1e6)),
    String(-int(0, 1e6)),
    String(uniform(-1e3, 1e3)),
    "0",
    "-0",
    "1e3",
    "1E-7",
    "0x10",
    "3.14",
    ".5",
    "5.",
    "Infinity",
    "NaN",
    "00042",
    "+7",
  ]);
}
function linkSeed(): string {
  const kind = rng();
  if (kind < 0.3) return `${pick(["amber", "brisk", "calm", "coral"])}-${pick(["heron", "otter", "reef"])}-${int(10, 99)}`;
  if (kind < 0.45) return numericLooking();
  if (kind < 0.55) return pick(WORDS);
  if (kind < 0.65) return [...randomText(64)].slice(0, 64).join("");
  if (kind < 0.75) return [...Array.from({ length: int(1, 64) }, () => pick(ASTRAL)).join("")].slice(0, 64).join("");
  return randomText(int(1, 40)).replace(/\u0000/g, "0") || "x";
}

// -- ARC4 against npm seedrandom --------------------------------------------------------------------
function arcSeed(k: number): string | number {
  if (k === 0) return "";
  if (k === 1) return "\u0000";
  const kind = k % 10;
  if (kind === 0) return numericLooking();
  if (kind === 1) return pick([int(0, 1e9), -int(0, 1e9), uniform(-1e6, 1e6), 0, -0, 1e21, 1e-7, 2 ** 53, NaN, Infinity, -Infinity, 0.1, 5e-324]);
  if (kind === 2) return randomText(64);
  if (kind === 3) return randomText(int(250, 700)); // past the key's 256 bytes: the smear wraps
  if (kind === 4) return Array.from({ length: int(1, 64) }, () => pick(ASTRAL)).join("");
  if (kind === 5) return `${linkSeed()}/points`;
  return randomText(int(1, 70));
}
for (let k = 0; k < SEEDS; k++) {
  const seed = arcSeed(k);
  const random = seedrandom(seed as string);
  const count = k % 50 === 0 ? 300 : 8;
  const doubles = Array.from({ length: count }, () => random());
  write({
    kind: "arc4",
    seed: typeof seed === "number" ? { number: String(seed) } : seed,
    doubles,
    int32: random.int32(),
    quick: random.quick(),
  });
}

// -- String(number) and toFixed ----------------------------------------------------------------------
const view = new DataView(new ArrayBuffer(8));
function randomDouble(): number {
  const kind = rng();
  if (kind < 0.4) {
    for (;;) {
      view.setUint32(0, Math.floor(rng() * 2 ** 32));
      view.setUint32(4, Math.floor(rng() * 2 ** 32));
      const v = view.getFloat64(0);
      if (Number.isFinite(v)) return v;
    }
  }
  if (kind < 0.55) return int(-1e9, 1e9) / pick([1, 2, 4, 8, 16, 1000, 3, 7]);
  if (kind < 0.7) return Number(uniform(-1e3, 1e3).toPrecision(int(1, 17)));
  if (kind < 0.8) return pick([1e21, 1e-7, 1e-6, 9.999999999999999e20, 1e20, 123e-20, 5e-324, 2 ** -1074, 2 ** 1023, 0.5, 0.0625, 1.0625]);
  if (kind < 0.9) return 2 ** int(-1074, 1023) * (chance(0.5) ? -1 : 1);
  return uniform(-1, 1) * 10 ** int(-30, 30);
}
const numbers = [];
for (let k = 0; k < 30000; k++) {
  const v = randomDouble();
  view.setFloat64(0, v);
  numbers.push([view.getBigUint64(0).toString(16).padStart(16, "0"), String(v), v.toFixed(3), v.toFixed(1)]);
}
write({ kind: "numbers", numbers });

// -- share queries -----------------------------------------------------------------------------------
function logUniform(lo: number, hi: number): number {
  return Math.exp(uniform(Math.log(lo), Math.log(hi)));
}
function stepSize(): number {
  const kind = rng();
  if (kind < 0.1) return 0.001;
  if (kind < 0.2) return 10_000;
  if (kind < 0.3) return 10;
  const v = logUniform(0.001, 10_000);
  return Math.min(10_000, Math.max(0.001, chance(0.5) ? Number(v.toPrecision(int(1, 6))) : v));
}
function coordinate(): number {
  const kind = rng();
  if (kind < 0.2) return int(-1000, 1000);
  if (kind < 0.3) return pick([-1_000_000, 1_000_000, 0]);
  return Math.round(uniform(-1, 1) * 10 ** uniform(0, 6));
}
function viaCount(): number {
  const kind = rng();
  if (kind < 0.6) return int(1, 12);
  if (kind < 0.9) return int(13, 120);
  if (kind < 0.98) return int(121, 400);
  return int(401, 1000);
}
function params(): Record<string, number> {
  const p: Record<string, number> = {};
  if (chance(0.9)) p.viaPointCount = viaCount();
  if (chance(0.7)) p.randPointCount = chance(0.9) ? int(0, 300) : int(301, 3000);
  if (chance(0.8)) p.stepSize = stepSize();
  if (chance(0.5)) {
    const [a, b] = [coordinate(), chance(0.1) ? NaN : coordinate()];
    const lo = Number.isNaN(b) ? a : Math.min(a, b);
    p.minX = lo;
    p.maxX = Number.isNaN(b) ? a : Math.max(a, b);
  }
  if (chance(0.5)) {
    const [a, b] = [coordinate(), coordinate()];
    p.minY = Math.min(a, b);
    p.maxY = chance(0.1) ? Math.min(a, b) : Math.max(a, b);
  }
  if (chance(0.5)) p.velThresh = chance(0.2) ? pick([0, 100_000]) : Math.round(logUniform(1, 100_000));
  if (chance(0.5)) p.accThresh = chance(0.2) ? pick([0, 100_000]) : Math.round(logUniform(1, 100_000));
  return p;
}
function viaValue(): string {
  const kind = rng();
  if (kind < 0.4) return String(int(-1000, 1000));
  if (kind < 0.6) return String(uniform(-1e6, 1e6));
  if (kind < 0.7) return pick(["-0", "0", "1e5", "-2.5E+3", "1.5e-3", ".25", "7.", "+12"]);
  if (kind < 0.75) return String(uniform(1e6, 1e7) * (chance(0.5) ? -1 : 1)); // clamped
  return String(Number(uniform(-1e4, 1e4).toPrecision(int(1, 8))));
}
function viaText(): string {
  const count = chance(0.8) ? int(1, 20) : int(21, 200);
  return Array.from({ length: count }, () => Array.from({ length: 6 }, viaValue).join(",")).join(";");
}
/** A query as a person or a tool might write one: corrections and all. */
function messyQuery(): string {
  const parts: string[] = [];
  const seed = chance(0.9) ? linkSeed() : "";
  if (seed !== "" || chance(0.5)) parts.push(`seed=${encodeURIComponent(seed)}`);
  const keys = ["n", "r", "T", "x0", "x1", "y0", "y1", "v", "a"];
  for (const key of keys) {
    if (!chance(0.4)) continue;
    // n stays within 1 000 (a larger one only costs time): its own list of values.
    if (key === "n" || key === "r") {
      const most = key === "n" ? "1e3" : "3000";
      parts.push(`${key}=${pick([String(int(-5, 1000)), " 12 ", "", "abc", "7.5", "+3", "-0", most, "0x10", "1e2"])}`);
      continue;
    }
    const value = pick([
      String(int(-5, 2000)),
      String(uniform(-2e6, 2e6)),
      " 12 ",
      "",
      "abc",
      "1e400",
      "0x10",
      "7.5",
      "+3",
      "-0",
      "%2012",
      "1e-4",
      "99999999",
    ]);
    parts.push(`${key}=${value}`);
  }
  if (chance(0.2)) parts.push(`fv=${pick(["1", "2", " 1", "x"])}`);
  if (chance(0.2)) parts.push(`${pick(["zoom", "N", "seed", "n"])}=${int(0, 9)}`);
  if (chance(0.3)) parts.push(`via=${chance(0.7) ? viaText() : pick(["", "1,2,3", "1,2,3,4,5,6;", "a,b,c,d,e,f", "1,2,3,4,5,6;7,8,9,10,11,12"])}`);
  if (chance(0.1)) parts.push("&&");
  let q = parts.join("&");
  if (chance(0.1)) q = `?${q}`;
  return q;
}

let queries = 0;
const trajectoryEvery = Math.max(1, Math.floor(QUERIES / 150));
for (let k = 0; k < QUERIES; k++) {
  let query: string;
  const kind = k < 4 ? k : rng() < 0.15 ? 9 : rng() < 0.15 ? 8 : 7;
  if (kind === 0) query = toQuery({ stepSize: 0.001 }, "tiny-T");
  else if (kind === 1) query = toQuery({ stepSize: 10_000, viaPointCount: 50 }, "huge-T");
  else if (kind === 2) query = toQuery({ viaPointCount: 1000 }, "a thousand");
  else if (kind === 3) query = toQuery({ viaPointCount: 1, randPointCount: 100_000 }, "many points");
  else if (kind === 9) query = messyQuery();
  else {
    const p = params();
    const seed = linkSeed();
    const via = kind === 8 ? parseQuery(`via=${viaText()}`).viaPoints : null;
    query = toQuery(p, seed, via);
  }
  const parsed = parseQuery(query);
  const seed = parsed.seed ?? "fallback";
  const result = generate(parsed.params, seed, parsed.viaPoints);
  const json = toJSON(result);
  // The whole text for the first few (to show a difference), its digest for every one.
  const record: Record<string, unknown> = { kind: "query", query, parsed, sha256: digest(json), bytes: json.length };
  if (k < 40) record.json = json;
  if (k % trajectoryEvery === 0 && result.contour.viaPointCount <= 60) {
    const options: { count: number; by: "time" | "length"; duration?: number } = {
      count: chance(0.8) ? int(1, 400) : int(401, 5000),
      by: chance(0.5) ? "time" : "length",
    };
    if (chance(0.4)) options.duration = result.contour.period * logUniform(1e-3, 1e3);
    const csv = toTrajectoryCSV(result.contour, options);
    record.trajectory = { options, sha256: digest(csv), csv: csv.length < 200_000 ? csv : undefined };
  }
  write(record);
  queries++;
}
write({ kind: "end", queries, seeds: SEEDS });
stream.end();
