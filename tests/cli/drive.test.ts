// `generate`'s retimed and robot formats, called in-process: the limits flags read strictly
// (a bad value is a usage error in the core's sentence, exit status 2), each format's output
// the library's bytes.

import { PassThrough } from "node:stream";
import { describe, expect, it } from "vitest";
import { fromFile, fromJSON, generate, retime, toJSON, toRetimedCSV } from "../../src/core/index.ts";
import { UsageError } from "../../src/cli/errors.ts";
import { runGenerate } from "../../src/cli/generate.ts";
import { toCrazyflieCSV, toTumRaceline } from "../../src/formats/index.ts";

function output(args: string[]): string {
  const out = new PassThrough();
  let text = "";
  out.on("data", (chunk: Buffer) => (text += chunk.toString()));
  expect(runGenerate(["--seed", "misty-heron-42", ...args], out)).toBe(0);
  return text;
}

const { contour } = generate({}, "misty-heron-42");

describe("generate's own formats with limits", () => {
  it("carry the retimed lap as the app's files do: the JSON's retime object, the link's limits", () => {
    const loop = generate({}, "misty-heron-42");
    const limits = { vmax: 30, alat: 9.81 };
    const json = output(["--vmax", "30", "--alat", "9.81"]);
    expect(json).toBe(toJSON(loop, { retime: retime(loop.contour, limits) }));
    expect(fromJSON(json).retime).toEqual(limits);
    expect(output(["--vmax", "30", "--alat", "9.81", "--format", "query"])).toBe(
      "seed=misty-heron-42&vmax=30&alat=9.81\n",
    );
    expect(fromFile(output(["--vmax", "30", "--alat", "9.81", "--format", "svg"])).retime).toEqual(limits);
    expect(output(["--vmax", "30", "--format", "csv", "--comment"])).toMatch(
      /^# quintic-loops: \?seed=misty-heron-42&vmax=30\n/,
    );
    // Without limits, every byte is the plain export's.
    expect(output([])).toBe(toJSON(loop));
  });

  it("carry them in a track's query too, as its JSON's query has them, and refuse bad ones there", () => {
    const track = ["--track", "20", "--gap", "10", "--vmax", "30", "--alat", "9.81"];
    const query = output([...track, "--format", "query"]);
    expect(query).toBe("seed=misty-heron-42&track=20&gap=10&vmax=30&alat=9.81\n");
    expect(`${JSON.parse(output(track)).query}\n`).toBe(query);
    const bad = ["--seed", "s", "--track", "20", "--vmax", "0", "--format", "query"];
    expect(() => runGenerate(bad, new PassThrough())).toThrow("--vmax (top speed) must be a number");
  });
});

describe("generate --format retimed and robot formats", () => {
  it("writes the retimed CSV of the limits given, as the library does", () => {
    expect(output(["--vmax", "30", "--alat", "9.81", "--format", "retimed-csv", "--rows", "50"])).toBe(
      toRetimedCSV(contour, { vmax: 30, alat: 9.81 }, { count: 50, by: "time" }),
    );
    expect(
      output([
        "--vmax",
        "30",
        "--alat",
        "9.81",
        "--along",
        "3",
        "--grip",
        "ellipse",
        "-f",
        "tum-raceline",
        "--rows",
        "20",
      ]),
    ).toBe(toTumRaceline(contour, { vmax: 30, alat: 9.81, along: 3, grip: "ellipse" }, { count: 20 }));
    expect(output(["--format", "crazyflie-csv", "--duration", "20", "--scale", "0.01"])).toBe(
      toCrazyflieCSV(contour, { duration: 20, scale: 0.01 }).csv,
    );
    expect(output(["--vmax", "30", "--format", "ros-path-yaml", "--rows", "5"])).toContain("poses:\n  - header:");
    expect(output(["--format", "ros-multidof-yaml", "--rows", "5"])).toContain("time_from_start:");
  });

  it.each([
    [["--vmax", "0", "--format", "retimed-csv"], "--vmax (top speed) must be a number from 1e-9 to 1000000000, got 0"],
    [
      ["--vmax", "fast", "--format", "retimed-csv"],
      '--vmax (top speed) must be a number from 1e-9 to 1000000000, got "fast"',
    ],
    [["--vmax", "30", "--alat=-1", "--format", "retimed-csv"], "--alat (lateral acceleration limit) must be a number"],
    [["--alat", "9.81", "--format", "retimed-csv"], "--alat goes with --vmax"],
    [["--vmax", "3", "--grip", "ellipse", "--format", "retimed-csv"], "--grip=ellipse needs both alat and along"],
    [["--format", "tum-raceline"], "--format tum-raceline is a retimed lap: give its limits, at least --vmax"],
    [["--vmax", "30", "--duration", "5", "--format", "ros-path-yaml"], "applies to the loop's own timing"],
    [["--format", "crazyflie-csv", "--yaw", "north"], "--yaw north is not allowed (allowed: zero, tangent)"],
  ])("refuses %j with a sentence (exit status 2)", (args, sentence) => {
    expect(() => runGenerate(["--seed", "s", ...args], new PassThrough())).toThrow(UsageError);
    expect(() => runGenerate(["--seed", "s", ...args], new PassThrough())).toThrow(sentence);
  });
});
