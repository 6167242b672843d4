// The widget's first file (issue 21): what a page that embeds one looping curve downloads before
// it draws. Built as the package's lib/standalone/ copy is (vite.widget.config.ts, no app beside
// it), measured gzip -9. What a feature needs only once it is used is in chunks beside it
// (src/widget/lazy.ts), each holding its feature and none holding another's.

import { mkdtempSync, readdirSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { build } from "vite";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { widgetBuild } from "../../vite.widget.config.ts";
import { ROOT } from "../support/cli.ts";

/**
 * The first file's gzipped bytes at most. Issue 21's goal is 20 480; this ceiling holds what the
 * split reaches today (29 795 bytes) so that it cannot grow back while the rest of the way is
 * made. The painter's colour-by, track and edit steps are no longer in it (render's LoopPainter
 * takes them as PainterSteps; the widget adds colour-by's and the track's with their chunks).
 * What keeps it above the goal: the core a first frame runs (the contour's eager arc-length
 * table, generation, the parameter checks with their "did you mean" names), and the readers of
 * `via`, the track keys and the retiming keys, which the reflected properties need synchronously.
 */
const FIRST_FILE_GZIP_CEILING = 30_000;

let dir = "";
let files: string[] = [];
const text = (name: string) => readFileSync(join(dir, name), "utf8");
const chunk = (feature: string) => {
  const name = files.find((f) => f.startsWith(`quintic-loop-${feature}-`));
  expect(name, `the ${feature} chunk`).toBeDefined();
  return text(name!);
};

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), "quintic-widget-size-"));
  const config = widgetBuild({ outDir: dir, appBesideModule: false });
  await build({ ...config, configFile: false, root: ROOT, logLevel: "error" });
  files = readdirSync(dir);
}, 120_000);
afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

describe("the widget's first file", () => {
  it(`is at most ${FIRST_FILE_GZIP_CEILING} bytes gzipped, and imports its chunks only with import()`, () => {
    const first = text("quintic-loop.js");
    const gzipped = gzipSync(first, { level: 9 }).length;
    expect(gzipped).toBeLessThanOrEqual(FIRST_FILE_GZIP_CEILING);
    // No static import: the first file is one request; its chunks come only when asked for.
    expect(first).not.toMatch(/^import\b|[;}]import\s*[{*"'`]/);
    for (const feature of ["morphCycle", "controlBar", "track", "retimePace", "colour"]) {
      const name = files.find((f) => f.startsWith(`quintic-loop-${feature}-`))!;
      expect(first).toContain(`import(\`./${name}\`)`);
    }
  });

  it("leaves each feature's code to its chunk: morph, the control bar and Record, the track, the retimed pace, colour-by", () => {
    const first = text("quintic-loop.js");
    const features: [string, string][] = [
      ["morphCycle", "attribute morph is off for n"],
      ["controlBar", "Record one lap"],
      ["controlBar", "Play or pause the tracing point"],
      ["track", "the via points are not a valid track"],
      ["retimePace", "has no retimed lap"],
      // Colour-by: the legend's figures (render's colourLegend) and the painter's coloured strokes.
      ["colour", "units per time unit"],
    ];
    for (const [feature, words] of features) {
      expect(first, words).not.toContain(words);
      expect(chunk(feature), words).toContain(words);
    }
    // Each chunk takes what it shares with the first file from it, not a copy.
    for (const feature of ["morphCycle", "controlBar", "track", "retimePace", "colour"]) {
      expect(chunk(feature)).toMatch(/^import\{[^}]+\}from"\.\/quintic-loop\.js";/);
    }
    // The recorder stays its own file, loaded on the first recording.
    expect(files).toContain("quintic-loop-record.js");
    expect(chunk("controlBar")).toContain("./quintic-loop-record.js");
  });
});
