// The `quintic-loops` command, built as it ships (lib/cli.js), run in a child process: every
// command and format reads back to what the core gives, batch output does not depend on the
// worker count, bad input is one line and exit status 2 with nothing written, and an
// interrupted batch leaves nothing behind.

import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { PassThrough } from "node:stream";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  evenlySpacedPoints,
  fileMetadata,
  fromJSON,
  generate,
  parseQuery,
  toCSV,
  toJSON,
  toQuery,
  toSVG,
  type ContourParams,
  type Generated,
} from "../../src/core/index.ts";
import { Progress, lineStart } from "../../src/cli/progress.ts";
import { buildCli, ROOT, run } from "../support/cli.ts";

let cli = "";
let dir = "";

beforeAll(() => {
  cli = buildCli("cli-test");
  dir = mkdtempSync(join(tmpdir(), "quintic-cli-"));
}, 120_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

/**
 * The app's Export SVG (src/app/files/exports.ts) with its default display, and its metadata
 * (issue 20): the command knows no address of the app, so its link is the query alone.
 */
function appSVG(g: Generated): string {
  const b = g.contour.bounds;
  const tolerance = Math.max(0.05, 1e-6 * Math.max(b.maxX - b.minX, b.maxY - b.minY));
  return toSVG(g.contour, { tolerance, showViaPoints: true, randomPoints: g.randomPoints, metadata: fileMetadata(g) });
}

const PARAMS: Partial<ContourParams> = { viaPointCount: 7, stepSize: 12.5, minX: -100, randPointCount: 5 };
const FLAGS = ["--n", "7", "--T", "12.5", "--x0=-100", "--r", "5"];

describe("quintic-loops generate", () => {
  it("prints the app's Export JSON, byte for byte, from flags, a query or a whole URL", async () => {
    const expected = toJSON(generate(PARAMS, "misty-heron-42"));
    const fromFlags = await run(cli, ["generate", "--seed", "misty-heron-42", ...FLAGS]);
    expect(fromFlags.status).toBe(0);
    expect(fromFlags.stderr).toBe("");
    expect(fromFlags.stdout).toBe(expected);
    const query = toQuery(PARAMS, "misty-heron-42");
    const fromUrl = await run(cli, ["generate", "--query", `https://example.org/loops/?${query}#x`]);
    expect(fromUrl.stdout).toBe(expected);
    // Flags win over the query's keys.
    const other = toQuery({ ...PARAMS, viaPointCount: 3 }, "misty-heron-42");
    const mixed = await run(cli, ["generate", "--query", `?${other}`, "--n", "7"]);
    expect(mixed.stdout).toBe(expected);
  });

  it("reads an edited contour (via) and an emoji seed as a share link does", async () => {
    const via = "0,0,100,0,0,20;300,200,-50,80,0,0;150,-40,0,-90,10,0";
    const parsed = parseQuery(`seed=${encodeURIComponent("🐙 tracks")}&via=${via}`);
    const expected = toJSON(generate(parsed.params, "🐙 tracks", parsed.viaPoints));
    const result = await run(cli, ["generate", "--seed", "🐙 tracks", "--via", via]);
    expect(result.stdout).toBe(expected);
    expect(fromJSON(result.stdout).viaPoints).toHaveLength(3);
  });

  it("writes svg, csv and query that read back to the same loop", async () => {
    const g = generate(PARAMS, "s");
    const [svg, plain, csv, even, query] = await Promise.all([
      run(cli, ["generate", "-s", "s", ...FLAGS, "--format", "svg"]),
      run(cli, ["generate", "-s", "s", ...FLAGS, "-f", "svg", "--plain"]),
      run(cli, ["generate", "-s", "s", ...FLAGS, "-f", "csv"]),
      run(cli, ["generate", "-s", "s", ...FLAGS, "-f", "csv", "--even", "40"]),
      run(cli, ["generate", "-s", "s", ...FLAGS, "-f", "query"]),
    ]);
    expect(svg.stdout).toBe(appSVG(g));
    expect(svg.stdout).toMatch(/<svg[\s\S]*<\/svg>\n$/);
    expect(plain.stdout).not.toContain("<circle");
    expect(plain.stdout.length).toBeLessThan(svg.stdout.length);
    expect(csv.stdout).toBe(toCSV(g.randomPoints));
    const rows = csv.stdout.trim().split("\n");
    expect(rows[0]).toBe("x,y,t,s");
    expect(rows.slice(1).map((row) => row.split(",").map(Number))).toEqual(
      g.randomPoints.map((p) => [p.x, p.y, p.t, p.s]),
    );
    expect(even.stdout).toBe(toCSV(evenlySpacedPoints(g.contour, 40)));
    expect(query.stdout).toBe(`${toQuery(PARAMS, "s")}\n`);
    const back = parseQuery(query.stdout.trim());
    expect(back.problems).toEqual([]);
    expect(toJSON(generate(back.params, back.seed as string))).toBe(toJSON(g));
  });

  it("writes --out whole, leaving no temporary file", async () => {
    const out = join(dir, "one.json");
    const result = await run(cli, ["generate", "-s", "s", "-o", out]);
    expect(result.status).toBe(0);
    expect(result.stdout).toBe("");
    expect(readFileSync(out, "utf8")).toBe(toJSON(generate({}, "s")));
    expect(readdirSync(dir).filter((name) => name.endsWith(".tmp"))).toEqual([]);
  });

  it("has --help with examples, and --version", async () => {
    const version = (JSON.parse(readFileSync(join(ROOT, "package.json"), "utf8")) as { version: string }).version;
    const [v, main, gen, batch, helpBatch] = await Promise.all([
      run(cli, ["--version"]),
      run(cli, ["--help"]),
      run(cli, ["generate", "--help"]),
      run(cli, ["batch", "-h"]),
      run(cli, ["help", "batch"]),
    ]);
    expect(v.stdout).toBe(`${version}\n`);
    expect(main.stdout).toContain("quintic-loops generate");
    expect(gen.stdout).toMatch(/Examples:\n {2}quintic-loops generate/);
    expect(gen.stdout).toContain(
      "--T    time from one via point to the next (a number from 0.001 to 10000; default 10)",
    );
    expect(batch.stdout).toMatch(/Examples:\n {2}quintic-loops batch/);
    expect(helpBatch.stdout).toBe(batch.stdout);
    for (const r of [v, main, gen, batch]) expect(r.status).toBe(0);
  });
});

describe("quintic-loops batch", () => {
  const params = ["--n", "6", "--r", "3", "--T", "3.5"];

  it("writes the same JSON Lines with 1 and 2 workers, each line the core's document", async () => {
    const one = join(dir, "one.jsonl");
    const two = join(dir, "two.jsonl");
    const [a, b] = await Promise.all([
      run(cli, ["batch", "-c", "300", "-p", "set", ...params, "-o", one, "-j", "1"]),
      run(cli, ["batch", "-c", "300", "-p", "set", ...params, "-o", two, "-j", "2"]),
    ]);
    expect(a.status).toBe(0);
    expect(b.status).toBe(0);
    expect(a.stderr).toMatch(/^wrote 300 loops to .*one\.jsonl in .* \(.* loops\/s, 1 worker\)\n$/);
    expect(b.stderr).toMatch(/2 workers\)\n$/);
    const text = readFileSync(one, "utf8");
    expect(readFileSync(two, "utf8")).toBe(text);
    const lines = text.split("\n");
    expect(lines.pop()).toBe("");
    expect(lines).toHaveLength(300);
    const p = { viaPointCount: 6, randPointCount: 3, stepSize: 3.5 };
    for (const i of [0, 1, 150, 299]) {
      expect(lines[i]).toBe(JSON.stringify(JSON.parse(toJSON(generate(p, `set-${i}`)))));
    }
    expect(lines.map((line) => (JSON.parse(line) as { seed: string }).seed)).toEqual(
      Array.from({ length: 300 }, (_, i) => `set-${i}`),
    );
  });

  it("writes CSV (seed,x,y,t,s) in seed order, the same with 1 and 2 workers", async () => {
    const [a, b] = await Promise.all([
      run(cli, ["batch", "-c", "120", "-p", 'a,"b', ...params, "-f", "csv", "-o", "-", "-j", "1", "-q"]),
      run(cli, ["batch", "-c", "120", "-p", 'a,"b', ...params, "-f", "csv", "-o", "-", "-j", "2", "-q"]),
    ]);
    expect(a.stderr).toBe("");
    expect(b.stdout).toBe(a.stdout);
    const rows = a.stdout.trim().split("\n");
    expect(rows[0]).toBe("seed,x,y,t,s");
    expect(rows).toHaveLength(1 + 120 * 3);
    const g = generate({ viaPointCount: 6, randPointCount: 3, stepSize: 3.5 }, 'a,"b-7');
    const mine = toCSV(g.randomPoints)
      .trim()
      .split("\n")
      .slice(1)
      .map((row) => `"a,""b-7",${row}`);
    expect(rows.slice(1 + 7 * 3, 1 + 8 * 3)).toEqual(mine);
  });

  it("writes an svg-dir, one file a seed, the same with 1 and 2 workers", async () => {
    const one = join(dir, "svg1");
    const two = join(dir, "svg2");
    const [a, b] = await Promise.all([
      run(cli, ["batch", "-c", "20", "-p", "pic", "-f", "svg-dir", "-o", one, "-j", "1", "-q"]),
      run(cli, ["batch", "-c", "20", "-p", "pic", "-f", "svg-dir", "-o", two, "-j", "2", "-q"]),
    ]);
    expect([a.status, b.status]).toEqual([0, 0]);
    const names = readdirSync(one).sort();
    expect(names).toEqual(Array.from({ length: 20 }, (_, i) => `pic-${i}.svg`).sort());
    expect(readdirSync(two).sort()).toEqual(names);
    for (const name of names) expect(readFileSync(join(two, name), "utf8")).toBe(readFileSync(join(one, name), "utf8"));
    expect(readFileSync(join(one, "pic-13.svg"), "utf8")).toBe(appSVG(generate({}, "pic-13")));
    expect(readdirSync(dir).filter((name) => name.endsWith(".tmp"))).toEqual([]);
  });
});

describe.concurrent("bad input", () => {
  const cases: [string, string[], RegExp][] = [
    [
      "a value out of range",
      ["generate", "-s", "s", "--T", "0"],
      /^--T=0 is out of range \(allowed: a number from 0\.001 to 10000\)$/,
    ],
    [
      "a fraction for a whole number",
      ["generate", "-s", "s", "--n", "2.5"],
      /^--n=2\.5 is not a whole number \(allowed: a whole number from 1 to 10000\)$/,
    ],
    [
      "not a number",
      ["batch", "-c", "5", "-o", "x.jsonl", "--v", "0x10"],
      /^--v=0x10 is not a number \(allowed: a whole number from 0 to 100000\)$/,
    ],
    [
      "a bad query value",
      ["generate", "--query", "seed=a&r=100001"],
      /^--query r=100001 is out of range \(allowed: a whole number from 0 to 100000\)$/,
    ],
    [
      "an unknown query key",
      ["generate", "--query", "seed=a&q=1"],
      /^--query: unknown key q \(allowed: seed, fv, n, r, T/,
    ],
    [
      "min above max",
      ["generate", "-s", "s", "--y0", "700"],
      /^--y0=700 is above y1=600 \(the default\) \(allowed: y0 at most y1\)$/,
    ],
    [
      "a long seed",
      ["generate", "-s", "x".repeat(65)],
      /^--seed="x{60}…": seed must be 1 to 64 characters long, got 65$/,
    ],
    ["no seed", ["generate"], /--seed is required/],
    ["bad via", ["generate", "-s", "s", "--via", "1,2,3"], /^--via: via tuple 0 \("1,2,3"\) has 3 values, not 6$/],
    ["an unknown flag", ["generate", "-s", "s", "--colour", "red"], /^generate: unknown flag --colour$/],
    ["a misspelt flag", ["generate", "--seeds", "s"], /^generate: unknown flag --seeds; did you mean --seed\?$/],
    [
      "--seed in a batch",
      ["batch", "-c", "5", "-o", "x.jsonl", "--seed", "a"],
      /^batch: unknown flag --seed: batch draws its seeds as P-0 … P-\(N-1\); set P with --seed-prefix \(-p\)$/,
    ],
    [
      "a flag given twice",
      ["generate", "-s", "a", "--seed", "b"],
      /^generate: --seed is given twice \(as -s and --seed\); give each flag once$/,
    ],
    [
      "a contour flag given twice",
      ["generate", "-s", "a", "--n", "3", "--n", "4"],
      /^generate: --n is given twice; give each flag once$/,
    ],
    [
      "a flag without its value",
      ["generate", "-s", "s", "--n"],
      /^generate: --n needs a value \(allowed: a whole number from 1 to 10000\)$/,
    ],
    ["a short flag without its value", ["batch", "-o", "x.jsonl", "-c"], /^batch: --count needs a value$/],
    ["a value for a switch", ["generate", "-s", "s", "--plain=yes", "-f", "svg"], /^generate: --plain takes no value/],
    [
      "a negative value without =",
      ["generate", "-s", "s", "--x0", "-5"],
      /--x0 needs a value; write a negative one as --x0=-100/,
    ],
    [
      "a bad format",
      ["batch", "-c", "5", "-o", "x", "-f", "json"],
      /^--format json is not allowed \(allowed: jsonl, csv, svg-dir, plot-sheet, retimed-csv, retimed-json, crazyflie-csv, ros-path-yaml, ros-multidof-yaml, tum-raceline, tum-csv, ros-map, track-svg\)$/,
    ],
    [
      "a bad count",
      ["batch", "-c", "0", "-o", "x.jsonl"],
      /^--count 0 is not allowed \(allowed: a whole number from 1 to 100000000\)$/,
    ],
    [
      "a bad jobs",
      ["batch", "-c", "5", "-o", "x.jsonl", "-j", "two"],
      /^--jobs two is not allowed \(allowed: a whole number from 1 to 256\)$/,
    ],
    [
      "a seed in a batch query",
      ["batch", "-c", "5", "-o", "x.jsonl", "--query", "seed=a"],
      /batch draws its own seeds/,
    ],
    [
      "a prefix too long",
      ["batch", "-c", "100", "-p", "p".repeat(62), "-o", "x.jsonl"],
      /^--seed-prefix "p+…" is too long for --count 100: .* \(allowed: a prefix of at most 61 characters/,
    ],
    ["an unknown command", ["make"], /^unknown command "make"/],
  ];

  it.each(cases)("%s: exit 2, one line, nothing written", async (_, args, message) => {
    const cwd = mkdtempSync(join(dir, "bad-"));
    const result = await run(cli, args, { cwd });
    expect(result.status).toBe(2);
    expect(result.stdout).toBe("");
    const lines = result.stderr.split("\n");
    expect(lines).toHaveLength(2);
    expect(lines[0].replace(/^quintic-loops: /, "")).toMatch(message);
    expect(readdirSync(cwd)).toEqual([]);
  });

  it("an --out that cannot be written stops before any work", async () => {
    const file = join(dir, "a-file");
    writeFileSync(file, "");
    // 10^8 loops: had it started the work, the test's own timeout would end it.
    const result = await run(cli, ["batch", "-c", "100000000", "-o", join(file, "out.jsonl")]);
    expect(result.status).toBe(2);
    expect(result.stderr).toMatch(/^quintic-loops: --out ".*a-file\/out\.jsonl" cannot be written \(ENOTDIR\)\n$/);
    const missing = await run(cli, ["generate", "-s", "s", "-o", join(dir, "no/such/folder.json")]);
    expect(missing.stderr).toMatch(/cannot be written \(its folder does not exist\)/);
    const full = join(dir, "full");
    await run(cli, ["batch", "-c", "2", "-f", "svg-dir", "-o", full, "-q"]);
    const again = await run(cli, ["batch", "-c", "2", "-f", "svg-dir", "-o", full]);
    expect(again.status).toBe(2);
    expect(again.stderr).toMatch(/is a folder with files in it/);
  });
});

describe("interruption", () => {
  it("Ctrl+C (SIGINT) stops a batch with exit status 130 and leaves no file, partial or temporary", async () => {
    const cwd = mkdtempSync(join(dir, "int-"));
    const existing = join(cwd, "keep.jsonl");
    writeFileSync(existing, "old\n");
    let sent = false;
    const result = await run(cli, ["batch", "-c", "10000000", "-o", "keep.jsonl", "-j", "2"], {
      cwd,
      started: (child) => {
        // Interrupt once the temporary file holds some lines.
        const poll = setInterval(() => {
          const tmp = readdirSync(cwd).find((name) => name.endsWith(".tmp"));
          if (tmp !== undefined && readFileSync(join(cwd, tmp), "utf8").length > 10_000) {
            clearInterval(poll);
            sent = child.kill("SIGINT");
          }
        }, 25);
        child.on("close", () => clearInterval(poll));
      },
    });
    expect(sent).toBe(true);
    expect(result.status).toBe(130);
    // stderr is a pipe here, not a terminal: the plain sentence, no escape code.
    expect(result.stderr).toBe("quintic-loops: interrupted (SIGINT); nothing written\n");
    expect(readdirSync(cwd)).toEqual(["keep.jsonl"]);
    expect(readFileSync(existing, "utf8")).toBe("old\n");
    expect(existsSync(join(cwd, "keep.jsonl"))).toBe(true);
  });
});

describe("progress line", () => {
  it("updates one line in place on a terminal and nothing elsewhere", () => {
    const tty = Object.assign(new PassThrough(), { isTTY: true }) as unknown as NodeJS.WriteStream;
    let shown = "";
    (tty as unknown as PassThrough).on("data", (chunk: Buffer) => (shown += chunk.toString()));
    const progress = new Progress(1000, tty);
    progress.update(1000);
    progress.clear();
    // eslint-disable-next-line no-control-regex -- the terminal's "erase line" is the point
    expect(shown).toMatch(/^\r\x1b\[2K1,000\/1,000 loops 100% {2}[\d,]+\/s {2}ETA [\d.]+ s\r\x1b\[2K$/);
    const pipe = Object.assign(new PassThrough(), { isTTY: false }) as unknown as NodeJS.WriteStream;
    let piped = "";
    (pipe as unknown as PassThrough).on("data", (chunk: Buffer) => (piped += chunk.toString()));
    new Progress(10, pipe).update(10);
    expect(piped).toBe("");
  });

  it("uses no escape code under NO_COLOR or TERM=dumb: a carriage return and spaces", () => {
    for (const env of [{ NO_COLOR: "1" }, { TERM: "dumb" }]) {
      const tty = Object.assign(new PassThrough(), { isTTY: true }) as unknown as NodeJS.WriteStream;
      let shown = "";
      (tty as unknown as PassThrough).on("data", (chunk: Buffer) => (shown += chunk.toString()));
      const progress = new Progress(1000, tty, true, env);
      progress.update(1000);
      progress.clear();
      expect(shown).not.toContain("\x1b");
      expect(shown).toMatch(/^\r1,000\/1,000 loops 100%.*\r {20,}\r$/);
    }
    expect(lineStart({ isTTY: true }, 5, {})).toBe("\r\x1b[2K");
    expect(lineStart({ isTTY: true }, 5, { NO_COLOR: "1" })).toBe("\r     \r");
    expect(lineStart({ isTTY: false }, 5, {})).toBe("");
  });
});
