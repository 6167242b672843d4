// `quintic-loops generate --from FILE`: the loop a file Quintic Loops wrote holds, in any format
// generate writes, the same bytes as from the flags; a file without one, or with values that
// had to be corrected, is one line and exit status 2 with nothing written. `--comment` puts the
// link in a CSV's first line.

import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { deflateSync } from "node:zlib";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  fileMetadata,
  generate,
  generateTrack,
  handTrack,
  retime,
  toCSV,
  toJSON,
  toTumCSV,
  toPlotSheet,
  toQuery,
  withPNGMetadata,
  type ViaPoint,
} from "../../src/core/index.ts";
import { crc32 } from "../../src/core/codec/pngText.ts";
import { buildCli, run } from "../support/cli.ts";

let cli = "";
let dir = "";

beforeAll(() => {
  cli = buildCli("cli-from-file-test");
  dir = mkdtempSync(join(tmpdir(), "quintic-from-"));
}, 120_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

function file(name: string, content: string | Uint8Array): string {
  const path = join(dir, name);
  writeFileSync(path, content);
  return path;
}

/** A 1 × 1 grey PNG: signature, IHDR, IDAT, IEND, each with its CRC. */
function tinyPNG(): Uint8Array {
  const chunk = (type: string, data: Uint8Array) => {
    const out = new Uint8Array(12 + data.length);
    new DataView(out.buffer).setUint32(0, data.length);
    out.set(new TextEncoder().encode(type), 4);
    out.set(data, 8);
    new DataView(out.buffer).setUint32(8 + data.length, crc32(out, 4, 8 + data.length));
    return out;
  };
  const parts = [
    Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a),
    chunk("IHDR", Uint8Array.of(0, 0, 0, 1, 0, 0, 0, 1, 8, 0, 0, 0, 0)),
    chunk("IDAT", new Uint8Array(deflateSync(Uint8Array.of(0, 128)))),
    chunk("IEND", new Uint8Array(0)),
  ];
  return Uint8Array.from(parts.flatMap((p) => [...p]));
}

const via: ViaPoint[] = [
  { x: 0, y: 0, vx: 100, vy: 0, ax: 0, ay: 20 },
  { x: 300, y: 200.5, vx: -50, vy: 80, ax: 0, ay: 0 },
  { x: -120, y: 90, vx: 0, vy: -60, ax: 5, ay: 0 },
];

describe("quintic-loops batch --format plot-sheet", () => {
  it("writes the loops P-0 … P-11 on one page, a layer each named by its seed", async () => {
    const out = join(dir, "sheet.svg");
    const result = await run(cli, ["batch", "-c", "12", "-p", "sheet", "-f", "plot-sheet", "-o", out, "-q"]);
    expect({ status: result.status, stderr: result.stderr }).toEqual({ status: 0, stderr: "" });
    const loops = Array.from({ length: 12 }, (_, i) => generate({}, `sheet-${i}`));
    const expected = toPlotSheet(loops, { size: "A4", orientation: "landscape", margin: 10, gutter: 5, seam: 0 });
    expect(readFileSync(out, "utf8")).toBe(expected);
    expect([...expected.matchAll(/inkscape:label="(sheet-\d+)"/g)].map((m) => m[1])).toEqual(loops.map((g) => g.seed));
    const tooMany = await run(cli, ["batch", "-c", "401", "-f", "plot-sheet", "-o", join(dir, "big.svg")]);
    expect(tooMany.status).toBe(2);
    expect(tooMany.stderr.trim()).toBe("quintic-loops: --format plot-sheet holds at most 400 loops, got --count 401");
  });

  it("takes --seeds, --labels, --margin and --gutter in mm, and refuses them elsewhere or out of range", async () => {
    const out = join(dir, "labelled.svg");
    const flags = ["--labels", "--margin", "15", "--gutter", "8", "--label-height", "3"];
    const result = await run(cli, ["batch", "--seeds", "a,b,c", "-f", "plot-sheet", ...flags, "-o", out, "-q"]);
    expect({ status: result.status, stderr: result.stderr }).toEqual({ status: 0, stderr: "" });
    const loops = ["a", "b", "c"].map((seed) => generate({}, seed));
    const options = {
      size: "A4",
      orientation: "landscape",
      seam: 0,
      labels: true,
      labelHeight: 3,
      margin: 15,
      gutter: 8,
    } as const;
    expect(readFileSync(out, "utf8")).toBe(toPlotSheet(loops, options));
    const elsewhere = await run(cli, ["batch", "-c", "2", "-f", "jsonl", "--labels", "-o", join(dir, "x.jsonl")]);
    expect(elsewhere.status).toBe(2);
    expect(elsewhere.stderr).toContain("--labels goes with --format plot-sheet");
    const wide = await run(cli, ["batch", "-c", "2", "-f", "plot-sheet", "--margin", "200", "-o", join(dir, "w.svg")]);
    expect(wide.status).toBe(2);
    expect(wide.stderr).toMatch(/margin/);
    expect(existsSync(join(dir, "w.svg"))).toBe(false);
    const letters = await run(cli, [
      "batch",
      "-c",
      "2",
      "-f",
      "plot-sheet",
      "--gutter",
      "wide",
      "-o",
      join(dir, "g.svg"),
    ]);
    expect(letters.status).toBe(2);
    expect(letters.stderr).toContain("--gutter wide is not allowed (allowed: a number of at least 0)");
  });
});

describe("quintic-loops generate --from", () => {
  it("reads the loop from its SVG, PNG, JSON and CSV, edits and all, and writes what the flags would", async () => {
    const g = generate({ stepSize: 4, randPointCount: 3 }, "from-a-file", via);
    const svg = await run(cli, [
      "generate",
      "--seed",
      "from-a-file",
      "--T",
      "4",
      "--r",
      "3",
      "--via",
      "0,0,100,0,0,20;300,200.5,-50,80,0,0;-120,90,0,-60,5,0",
      "-f",
      "svg",
    ]);
    expect(svg.status).toBe(0);
    const png = file("loop.png", withPNGMetadata(tinyPNG(), fileMetadata(g, "https://example.org/loops/")));
    const csv = await run(cli, ["generate", "--from", file("loop.svg", svg.stdout), "-f", "csv", "--comment"]);
    expect(csv.stdout).toBe(`# quintic-loops: ?${toQuery(g.params, g.seed, via)}\n${toCSV(g.randomPoints)}`);
    for (const path of [
      file("loop.svg", svg.stdout),
      png,
      file("loop.json", toJSON(g)),
      file("loop.csv", csv.stdout),
    ]) {
      const json = await run(cli, ["generate", "--from", path]);
      expect({ path, stderr: json.stderr, status: json.status }).toEqual({ path, stderr: "", status: 0 });
      expect(json.stdout).toBe(toJSON(g));
    }
  });

  it("keeps what the file says beyond the loop: a hand-set track's keys, a retimed lap's limits", async () => {
    // A drawn track whose via points were then set by hand: its files are still a track's.
    const drawn = generateTrack({ viaPointCount: 8 }, "alpha", { width: 20, gap: 10 });
    const moved = drawn.viaPoints.map((p, i) => (i === 0 ? { ...p, x: p.x + 1 } : p));
    const edited = handTrack(generate(drawn.params, "alpha", moved), { width: 20, gap: 10 });
    const path = file("edited-track.json", toJSON(edited));
    expect(JSON.parse(toJSON(edited)).track.attempts).toBeUndefined();
    const json = await run(cli, ["generate", "--from", path]);
    expect({ stderr: json.stderr, status: json.status }).toEqual({ stderr: "", status: 0 });
    expect(json.stdout).toBe(toJSON(edited));
    const tum = await run(cli, ["generate", "--from", path, "-f", "tum-csv"]);
    expect(tum.stdout).toBe(toTumCSV(edited));
    // A drawn track's file gives its track files without --track.
    const again = await run(cli, ["generate", "--from", file("track.json", toJSON(drawn)), "-f", "tum-csv"]);
    expect({ stderr: again.stderr, out: again.stdout }).toEqual({ stderr: "", out: toTumCSV(drawn) });
    // A retimed loop's limits come back; a flag beside them wins.
    const loop = generate({}, "from-a-file");
    const retimed = file("retimed.json", toJSON(loop, { retime: retime(loop.contour, { vmax: 30, alat: 2 }) }));
    expect((await run(cli, ["generate", "--from", retimed, "-f", "query"])).stdout).toBe(
      "seed=from-a-file&vmax=30&alat=2\n",
    );
    expect((await run(cli, ["generate", "--from", retimed, "--vmax", "12", "-f", "query"])).stdout).toBe(
      "seed=from-a-file&vmax=12&alat=2\n",
    );
  });

  it("refuses a file without a loop, a missing file, corrected values and flags beside it, in one line", async () => {
    const cases: [string[], RegExp][] = [
      [
        ["--from", file("plain.png", tinyPNG())],
        /--from ".*plain\.png": this PNG was not made by Quintic Loops \(it carries no quintic-loops text\)$/,
      ],
      [["--from", join(dir, "absent.svg")], /--from ".*absent\.svg" cannot be read \(no such file\)$/],
      [
        ["--from", file("range.csv", "# quintic-loops: ?seed=a&n=0\nx,y,t,s\n")],
        /n="0" is out of range; using 1 .*needs no correction\)$/,
      ],
      [
        ["--from", file("ok.json", toJSON(generate({}, "ok"))), "--n", "4"],
        /^--from gives the whole loop; leave out --n$/,
      ],
      [["-s", "s", "-f", "svg", "--comment"], /^--comment goes with --format csv$/],
    ];
    for (const [args, message] of cases) {
      const result = await run(cli, ["generate", ...args]);
      expect(result.status).toBe(2);
      expect(result.stdout).toBe("");
      expect(result.stderr.replace(/^quintic-loops: /, "").trim()).toMatch(message);
    }
  });
});
