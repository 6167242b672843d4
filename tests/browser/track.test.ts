// Issue 17 in the app: the Track folder. Turning it on draws the loop as generateTrack's track
// (the same attempts as the core's), with its edges and start/finish line, the attempts and the
// margins in the readout, and the keys in the link; a bad width in a link is the sentence and a
// valid loop; a setting with no valid track keeps the last good loop and says SPEC's sentence;
// Cancel stops a long draw; edit mode judges a track live while dragging and never refuses.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import {
  generate,
  generateTrack,
  handTrack,
  toJSON,
  toRosMap,
  toTrackJSON,
  toTrackSVG,
  toTumCSV,
} from "../../src/core/index.ts";
import { launchChromium } from "./support/browser.ts";
import { canvasImage, download, openApp, snapshot, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
const seed = "track-app-1";
let browser: Browser;
const opened: OpenedPage[] = [];

type TrackState = {
  keys: { width: number; gap: number; kmax?: number } | null;
  shown: null | { attempts: number | null; fails: string | null; whole: boolean; failing: number; start: unknown };
};
const track = (page: Page) =>
  page.evaluate(() => (window as unknown as { quinticLoops: { track(): TrackState } }).quinticLoops.track());
const search = (page: Page) => page.evaluate(() => location.search);
const toast = (page: Page) => page.locator("#toast").innerText();

async function open(query: string): Promise<Page> {
  const app = await openApp(browser, `${base}?${query}`, { reducedMotion: "reduce" });
  opened.push(app);
  await app.page.locator(".track-folder").waitFor();
  await app.page.locator(".track-folder > .lil-title").click();
  return app.page;
}

/** The Track folder's controller named `name`. */
const control = (page: Page, name: string) =>
  page.locator(".track-folder .lil-controller").filter({ has: page.locator(".lil-name", { hasText: name }) });

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  for (const app of opened) await app.close();
  await browser?.close();
});

describe("the Track folder", () => {
  it("turning Track on draws the track's edges; the readout gives the core's attempts and margins", async () => {
    const page = await open(`seed=${seed}&n=8`);
    const before = await canvasImage(page);
    expect((await track(page)).shown).toBeNull();
    await control(page, "track").first().locator("input[type=checkbox]").check();
    const expected = generateTrack({ viaPointCount: 8 }, seed, { width: 20, gap: 10 }).track;
    await expect.poll(async () => (await track(page)).shown?.attempts).toBe(expected.attempts);
    const state = await track(page);
    expect(state.keys).toEqual({ width: 20, gap: 10 });
    expect(state.shown).toMatchObject({ fails: null, whole: false, failing: 0, start: expected.start });
    const readout = page.locator(".track-readout");
    await expect.poll(() => readout.innerText()).toContain(`track valid · ${expected.attempts} attempt`);
    expect(await readout.innerText()).toContain(`curvature ${expected.stats.curvature.toPrecision(3)}`);
    await expect.poll(() => search(page)).toContain("track=20&gap=10");
    expect((await canvasImage(page)) === before).toBe(false);
  });

  it("a bad width in the link gives the sentence and a valid loop that is no track", async () => {
    const page = await open(`seed=${seed}&n=8&track=-5&gap=10`);
    const notice = page.locator("#notice");
    await expect.poll(() => notice.innerText()).toContain("track=-5 is out of range (allowed: 0 < track ≤ 100000)");
    expect(await notice.innerText()).toContain("gap ignored");
    expect(await track(page)).toEqual({ keys: null, shown: null });
    expect((await snapshot(page)).frames).toBeGreaterThan(0);
    await expect.poll(() => search(page)).not.toContain("track=");
  });

  it("a width with no valid track keeps the last good loop and shows SPEC's sentence", async () => {
    const page = await open(`seed=${seed}&n=8&track=20&gap=10`);
    const good = generateTrack({ viaPointCount: 8 }, seed, { width: 20, gap: 10 }).track;
    await expect.poll(async () => (await track(page)).shown?.attempts).toBe(good.attempts);
    const input = control(page, "width w").locator("input");
    await input.fill("250");
    await input.press("Enter");
    const words = `No track: no valid track for seed "${seed}" in 1000 attempts`;
    await expect.poll(() => toast(page), { timeout: 60_000 }).toContain(words);
    const state = await track(page);
    expect(state.keys).toEqual({ width: 20, gap: 10 });
    expect(state.shown).toMatchObject({ attempts: good.attempts, fails: null });
    await expect.poll(() => input.inputValue()).toBe("20");
    await expect.poll(() => page.locator(".track-verdict").innerText()).toContain(words);
    await expect.poll(() => search(page)).toContain("track=20&gap=10");
  });

  it("Cancel stops a long draw: the loop shown stays and the track is off", async () => {
    // n = 100 with a gap that shrinks the room for bends: 1 000 attempts take seconds.
    const page = await open(`seed=${seed}&n=100&track=5&gap=300`);
    const progress = page.locator(".track-progress");
    await progress.waitFor({ state: "visible", timeout: 30_000 });
    expect(await progress.innerText()).toContain("Drawing a track…");
    // The worker reports the attempt it has reached, and it moves on.
    await expect.poll(async () => /attempt (\d+) of 1 000/.exec(await progress.innerText())?.[1]).toMatch(/^\d+$/);
    const first = Number(/attempt (\d+) of 1 000/.exec(await progress.innerText())![1]);
    await expect
      .poll(async () => Number(/attempt (\d+) of 1 000/.exec(await progress.innerText())?.[1] ?? 0))
      .toBeGreaterThan(first);
    const shownBefore = (await snapshot(page)).period;
    await progress.locator("button", { hasText: "Cancel" }).click();
    await progress.waitFor({ state: "hidden" });
    expect(await toast(page)).toContain("Drawing the track was cancelled");
    expect(await track(page)).toEqual({ keys: null, shown: null });
    expect((await snapshot(page)).pending).toBe(false);
    await expect.poll(() => search(page)).not.toContain("track=");
    expect((await snapshot(page)).period).toBe(shownBefore);
  });

  it("saves the track files core writes, byte for byte: TUM CSV, ROS map PNG + YAML, SVG, JSON", async () => {
    const page = await open(`seed=${seed}&n=8&track=20&gap=10`);
    await expect.poll(async () => (await track(page)).shown?.attempts ?? null).not.toBeNull();
    const g = generateTrack({ viaPointCount: 8 }, seed, { width: 20, gap: 10 });
    const json = await download(page, "Export track JSON");
    expect(json.name).toBe(`quintic-loop-${seed}-track.json`);
    expect(json.text).toBe(toTrackJSON(g));
    expect((await download(page, "Export TUM CSV (centre line)")).text).toBe(toTumCSV(g));
    expect((await download(page, "Export track SVG (edges)")).text).toBe(toTrackSVG(g));
    const files: { name: string; bytes: Buffer }[] = [];
    const saved = new Promise<void>((done) => {
      page.on("download", async (file) => {
        const chunks: Buffer[] = [];
        for await (const chunk of await file.createReadStream()) chunks.push(chunk as Buffer);
        files.push({ name: file.suggestedFilename(), bytes: Buffer.concat(chunks) });
        if (files.length === 2) done();
      });
    });
    await page.getByRole("button", { name: "Export ROS map (PNG + YAML)", exact: true }).click();
    await saved;
    const image = `quintic-loop-${seed}-track.png`;
    const map = toRosMap(g, { image });
    const byName = Object.fromEntries(files.map((f) => [f.name, f.bytes]));
    expect(Buffer.from(map.png).equals(byName[image])).toBe(true);
    expect(byName[`quintic-loop-${seed}-track.yaml`].toString("utf8")).toBe(map.yaml);
  });

  it("edit mode judges a track live while dragging, in the error colour, and never refuses the drag", async () => {
    const page = await open(`seed=${seed}&n=8&track=20&gap=10`);
    await expect.poll(async () => (await track(page)).shown?.fails).toBeNull();
    await page.keyboard.press("e");
    const probe = (i: number) =>
      page.evaluate(
        (i) =>
          (
            window as unknown as { quinticLoops: { viaPointOnScreen(i: number): { x: number; y: number } | null } }
          ).quinticLoops.viaPointOnScreen(i),
        i,
      );
    await expect.poll(() => probe(0)).not.toBeNull();
    const from = (await probe(0))!;
    const to = (await probe(2))!;
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
    await page.mouse.move(to.x, to.y, { steps: 6 });
    // Mid-drag: the edited loop is judged (no attempts: hand-set via points), and it fails.
    await expect.poll(async () => (await track(page)).shown?.fails ?? null).not.toBeNull();
    const mid = (await track(page)).shown!;
    expect(mid.attempts).toBeNull();
    expect(mid.whole || mid.failing > 0).toBe(true);
    await page.mouse.up();
    const after = await track(page);
    expect(after.keys).toEqual({ width: 20, gap: 10 });
    await expect.poll(() => search(page)).toContain("via=");
    expect(await search(page)).toContain("track=20&gap=10");
    // The edit starts from the track's own via points (generateTrack's), not the seed's ordinary draw.
    const drawn = generateTrack({ viaPointCount: 8 }, seed, { width: 20, gap: 10 }).contour.viaPoints;
    const tuple = (p: (typeof drawn)[number]) => [p.x, p.y, p.vx, p.vy, p.ax, p.ay].map(String).join(",");
    const via = decodeURIComponent(new URLSearchParams(await search(page)).get("via") ?? "").split(";");
    expect(via).toHaveLength(8);
    expect(via.slice(1)).toEqual(drawn.slice(1).map(tuple));
    expect(via[0]).not.toBe(tuple(drawn[0]));
    await expect.poll(() => page.locator(".track-readout").innerText()).toContain("track fails");
    expect(await page.locator(".track-readout").innerText()).toContain("edited");
    // Its Export JSON is still a track's: core's track object without attempts, the keys in its link.
    const file = await download(page, "Export JSON");
    const doc = JSON.parse(file.text);
    expect(doc.edited).toBe(true);
    expect(doc.query).toMatch(/&track=20&gap=10&via=/);
    const mine = generate({ viaPointCount: 8 }, seed, doc.viaPoints);
    expect(file.text).toBe(toJSON(handTrack(mine, { width: 20, gap: 10 })));
  });
});
