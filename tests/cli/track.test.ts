// Tracks on the command line: --track/--gap/--kmax read strictly (exit 2, a sentence naming the
// value and its range, nothing written), each track file the library's bytes, ros-map's PNG and
// YAML pair, a seed with no valid track failing with nothing written, and batch failing or, with
// --skip-invalid, writing the valid ones and saying how many it skipped; --seeds, the retiming and
// track keys in --query and the robot formats in batch.

import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { PassThrough } from "node:stream";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { parse as parseYAML } from "yaml";
import {
  generate,
  generateTrack,
  toRetimedCSV,
  toRosMap,
  toTrackJSON,
  toTrackSVG,
  toTumCSV,
} from "../../src/core/index.ts";
import { UsageError } from "../../src/cli/errors.ts";
import { runGenerate } from "../../src/cli/generate.ts";
import { toCrazyflieCSV } from "../../src/formats/index.ts";
import { buildCli, run } from "../support/cli.ts";

const SEED = "misty-heron-42";
let cli = "";
let dir = "";

beforeAll(() => {
  cli = buildCli("cli-track-test");
  dir = mkdtempSync(join(tmpdir(), "quintic-cli-track-"));
}, 120_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

function output(args: string[]): string {
  const out = new PassThrough();
  let text = "";
  out.on("data", (chunk: Buffer) => (text += chunk.toString()));
  expect(runGenerate(["--seed", SEED, ...args], out)).toBe(0);
  return text;
}

function refused(args: string[]): string {
  try {
    runGenerate(["--seed", SEED, ...args], new PassThrough());
  } catch (error) {
    expect(error).toBeInstanceOf(UsageError);
    return (error as Error).message;
  }
  throw new Error(`generate ${args.join(" ")} was not refused`);
}

describe("generate --track", () => {
  const track = generateTrack({ viaPointCount: 8 }, SEED, { width: 20, gap: 10 });

  it("reads a track back --from its JSON or its SVG and writes the same track", () => {
    const json = join(dir, "from.json");
    writeFileSync(json, toTrackJSON(track));
    const svg = join(dir, "from.svg");
    writeFileSync(svg, output(["--n", "8", "--track", "20", "--gap", "10", "-f", "svg"]));
    for (const file of [json, svg]) {
      const out = new PassThrough();
      let text = "";
      out.on("data", (chunk: Buffer) => (text += chunk.toString()));
      expect(runGenerate(["--from", file], out)).toBe(0);
      expect(text).toBe(toTrackJSON(track));
    }
  });

  it("writes each track file as the library does", () => {
    const flags = ["--n", "8", "--track", "20", "--gap", "10"];
    expect(output(flags)).toBe(toTrackJSON(track));
    expect(output([...flags, "-f", "tum-csv", "--scale", "0.1", "--ds", "0.5"])).toBe(
      toTumCSV(track, { scale: 0.1, ds: 0.5 }),
    );
    expect(output([...flags, "-f", "track-svg", "--units-per-mm", "2"])).toBe(toTrackSVG(track, { scale: 2 }));
    expect(output([...flags, "-f", "track-svg", "--size", "A3", "--landscape", "--fit"])).toBe(
      toTrackSVG(track, { size: "A3", orientation: "landscape", fit: true }),
    );
    expect(output([...flags, "-f", "query"])).toBe(`${JSON.parse(toTrackJSON(track)).query}\n`);
    // The track keys and the limits may come in --query; a flag beside it wins.
    expect(output(["--query", "n=8&track=20&gap=10"])).toBe(toTrackJSON(track));
    expect(output(["--query", "n=8&track=30&gap=10", "--track", "20"])).toBe(toTrackJSON(track));
    expect(output(["--query", "vmax=30&alat=9.81", "-f", "retimed-csv", "--rows", "20"])).toBe(
      toRetimedCSV(generate({}, SEED).contour, { vmax: 30, alat: 9.81 }, { count: 20, by: "time" }),
    );
  }, 60_000);

  it("refuses bad values in a sentence naming the value and its range", () => {
    expect(refused(["--track", "abc"])).toBe("--track abc is not a number (allowed: a number, 0 < track ≤ 100000)");
    expect(refused(["--track", "0"])).toBe("--track 0 is out of range (allowed: a number, 0 < track ≤ 100000)");
    expect(refused(["--track", "20", "--gap=-1"])).toBe(
      "--gap -1 is out of range (allowed: a number, 0 ≤ gap ≤ 100000)",
    );
    expect(refused(["--track", "20", "--kmax", "NaN"])).toBe(
      "--kmax NaN is not a number (allowed: a number, 0 < kmax ≤ 1000000)",
    );
    expect(refused(["--track", "20", "--n", "2"])).toBe(
      "--n 2 is not allowed for a track (allowed: 3 to 100 with --track)",
    );
    expect(refused(["--track", "20", "--n", "101"])).toMatch(/^--n 101 is not allowed for a track/);
    expect(refused(["--track", "500", "--gap", "100"])).toBe(
      "--track 500 --gap 100 cannot fit: width + gap = 600 must be less than the bounds' smaller side, 600 (x1 − x0, y1 − y0)",
    );
    expect(refused(["--gap", "10"])).toBe("--gap goes with --track W");
    expect(refused(["-f", "tum-csv"])).toMatch(/^--format tum-csv is a track's file: give its width, --track W/);
    expect(refused(["--track", "20", "-f", "tum-csv", "--resolution", "1"])).toBe(
      "--resolution goes with --format ros-map",
    );
    expect(refused(["--track", "20", "-f", "ros-map"])).toMatch(/^--format ros-map writes two files: give --out NAME/);
    expect(refused(["--track", "20", "-f", "tum-csv", "--ds", "0"])).toBe(
      "--ds 0 is not allowed (allowed: a number above 0)",
    );
    expect(refused(["--track", "20", "--via", "0,0,1,0,0,0;100,0,-1,0,0,0;50,50,0,0,0,0"])).toMatch(
      /--track draws its own via points/,
    );
    expect(refused(["--query", "track=-3"])).toMatch(/^--track -3 is out of range/);
  });

  it("ros-map writes NAME.png and NAME.yaml, the YAML naming the PNG; no valid track exits 2 and writes nothing", async () => {
    const out = join(dir, "maps");
    mkdirSync(out);
    const ok = await run(
      cli,
      [
        "generate",
        "--seed",
        SEED,
        "--n",
        "8",
        "--track",
        "20",
        "--gap",
        "10",
        "-f",
        "ros-map",
        "--scale",
        "0.1",
        "-o",
        join(out, "map.yaml"),
      ],
      { cwd: dir },
    );
    expect(ok.status, ok.stderr).toBe(0);
    expect(readdirSync(out).sort()).toEqual(["map.png", "map.yaml"]);
    const map = toRosMap(track, { scale: 0.1, image: "map.png" });
    expect(Buffer.from(readFileSync(join(out, "map.png"))).equals(Buffer.from(map.png))).toBe(true);
    expect(readFileSync(join(out, "map.yaml"), "utf8")).toBe(map.yaml);
    expect(parseYAML(map.yaml).image).toBe("map.png");

    const none = join(dir, "none");
    mkdirSync(none);
    const bad = await run(
      cli,
      ["generate", "--seed", SEED, "--track", "20", "--kmax", "0.000001", "-f", "ros-map", "-o", join(none, "map")],
      { cwd: dir },
    );
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(
      /^quintic-loops: no valid track for seed "misty-heron-42" in 1000 attempts: most often \(\d+ times\) a bend was tighter than kmax allows; try/,
    );
    expect(readdirSync(none)).toEqual([]);
    const json = join(dir, "none.json");
    const bad2 = await run(cli, ["generate", "--seed", SEED, "--track", "20", "--kmax", "0.000001", "-o", json], {
      cwd: dir,
    });
    expect(bad2.status).toBe(2);
    expect(existsSync(json)).toBe(false);
  }, 60_000);
});

describe("batch --track", () => {
  // A hard setting where some seeds have a valid track and some have none (found with the library).
  const hard = ["--n", "6", "--track", "200", "--gap", "100"];
  const seeds = ["mix-0", "mix-1", "mix-2", "mix-3"];
  const valid = seeds.filter((seed) => {
    try {
      generateTrack({ viaPointCount: 6 }, seed, { width: 200, gap: 100 });
      return true;
    } catch {
      return false;
    }
  });

  it("fails on a seed with no valid track and writes nothing, or skips it with --skip-invalid and says so", async () => {
    expect(valid.length).toBeGreaterThan(0);
    expect(valid.length).toBeLessThan(seeds.length);
    const out = join(dir, "hard.jsonl");
    const failed = await run(cli, ["batch", "--seeds", seeds.join(","), ...hard, "-o", out, "--jobs", "2"], {
      cwd: dir,
    });
    expect(failed.status).toBe(2);
    expect(failed.stderr).toMatch(/no valid track for seed "mix-\d"/);
    expect(existsSync(out)).toBe(false);
    expect(readdirSync(dir).filter((f) => f.includes("hard"))).toEqual([]);

    const skipped = await run(
      cli,
      ["batch", "--seeds", seeds.join(","), ...hard, "-o", out, "--jobs", "2", "--skip-invalid"],
      { cwd: dir },
    );
    expect(skipped.status, skipped.stderr).toBe(0);
    const lines = readFileSync(out, "utf8").trimEnd().split("\n");
    expect(lines.map((line) => JSON.parse(line).seed)).toEqual(valid);
    const first = generateTrack({ viaPointCount: 6 }, valid[0], { width: 200, gap: 100 });
    expect(lines[0]).toBe(JSON.stringify(JSON.parse(toTrackJSON(first))));
    const missing = seeds.length - valid.length;
    expect(skipped.stderr).toContain(
      `skipped ${missing} of ${seeds.length} seeds with no valid track (--skip-invalid): `,
    );
    expect(skipped.stderr).toContain(`wrote ${valid.length} loops`);
  }, 120_000);

  it("writes the track files and the robot formats a file a seed into a new folder", async () => {
    const csvDir = join(dir, "centre");
    const r = await run(
      cli,
      ["batch", "--seeds", "a,b", "--n", "8", "--track", "20", "-f", "tum-csv", "--scale", "0.1", "-o", csvDir, "-q"],
      { cwd: dir },
    );
    expect(r.status, r.stderr).toBe(0);
    expect(readdirSync(csvDir).sort()).toEqual(["a.csv", "b.csv"]);
    expect(readFileSync(join(csvDir, "b.csv"), "utf8")).toBe(
      toTumCSV(generateTrack({ viaPointCount: 8 }, "b", { width: 20 }), { scale: 0.1 }),
    );
    const mapDir = join(dir, "maps-batch");
    const m = await run(
      cli,
      ["batch", "--count", "2", "-p", "t", "--track", "20", "-f", "ros-map", "--scale", "0.1", "-o", mapDir, "-q"],
      { cwd: dir },
    );
    expect(m.status, m.stderr).toBe(0);
    expect(readdirSync(mapDir).sort()).toEqual(["t-0.png", "t-0.yaml", "t-1.png", "t-1.yaml"]);
    expect(parseYAML(readFileSync(join(mapDir, "t-1.yaml"), "utf8")).image).toBe("t-1.png");
    const cfDir = join(dir, "crazyflie");
    const c = await run(
      cli,
      ["batch", "--seeds", "x,y", "-f", "crazyflie-csv", "--duration", "20", "-o", cfDir, "-q"],
      { cwd: dir },
    );
    expect(c.status, c.stderr).toBe(0);
    expect(readFileSync(join(cfDir, "y.csv"), "utf8")).toBe(
      toCrazyflieCSV(generate({}, "y").contour, { duration: 20, scale: 1, height: 1, yaw: "zero" }).csv,
    );
    const bad = await run(cli, ["batch", "--seeds", "x,x", "-o", join(dir, "dup.jsonl")], { cwd: dir });
    expect(bad.status).toBe(2);
    expect(bad.stderr).toBe("quintic-loops: --seeds lists x twice\n");
    const both = await run(cli, ["batch", "--seeds", "x", "--count", "3", "-o", join(dir, "dup.jsonl")], { cwd: dir });
    expect(both.status).toBe(2);
    expect(both.stderr).toBe("quintic-loops: --seeds lists the seeds itself; leave out --count\n");
    const skip = await run(cli, ["batch", "--count", "2", "--skip-invalid", "-o", join(dir, "s.jsonl")], { cwd: dir });
    expect(skip.status).toBe(2);
    expect(skip.stderr).toMatch(/--skip-invalid goes with --track/);
  }, 120_000);
});
