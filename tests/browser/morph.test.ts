// "Morph to next seed" in the real app: the frames between are real loops (C², values in range),
// the tracing point keeps going, and the end is exactly the target seed's document: its JSON
// byte for byte as Node writes it, its URL, one undo step. Then the widget's morph attribute.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { buildContour, fromJSON, generate, LIMITS, toJSON, toQuery } from "../../src/core/index.ts";
import { morphSeedAt } from "../../src/core/internal.ts";
import { expectC2 } from "../support/contourChecks.ts";
import { launchChromium } from "./support/browser.ts";
import { animationFrames, download, openApp, snapshot, type OpenedPage } from "./support/page.ts";
import { counters, frameCount, openWidgetPage } from "./support/widget.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=morph-from`);
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

const query = () => app.page.evaluate(() => location.search);
const toast = () => app.page.locator("#toast").textContent();
const morphField = () =>
  app.page.locator(".lil-gui .lil-controller", { hasText: "morph time (s)" }).first().locator("input");

interface Seen {
  json: string;
  t: number;
  morphing: boolean;
}

/** Records, at every animation frame until the morph is over, what Export JSON would write and t. */
function recordMorph(): Promise<void> {
  return app.page.evaluate(() => {
    type Hooks = { snapshot(): { t: number; morphing: boolean }; json(): string };
    const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
    const seen: Seen[] = [];
    (window as unknown as { morphSeen: Seen[] }).morphSeen = seen;
    let started = false;
    const tick = () => {
      const s = hooks.snapshot();
      seen.push({ json: hooks.json(), t: s.t, morphing: s.morphing });
      started ||= s.morphing;
      if (s.morphing || (!started && seen.length < 5000)) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

describe("morph to next seed (app)", () => {
  it("takes a morph time out of range as the nearest allowed one and refuses letters, each said with the range", async () => {
    await morphField().fill("abc");
    await morphField().press("Enter");
    await expect
      .poll(toast)
      .toContain('morph time (s): "abc" is not a number; keeping 3 (allowed: a number from 0.1 to 60)');
    expect(await morphField().inputValue()).toBe("3");
    for (const [bad, used] of [
      ["-1", "0.1"],
      ["1000", "60"],
    ]) {
      await morphField().fill(bad);
      await morphField().press("Enter");
      await expect
        .poll(toast)
        .toContain(`morph time (s): ${bad} is out of range; using ${used} (allowed: a number from 0.1 to 60)`);
      expect(await morphField().inputValue()).toBe(used);
    }
  });

  it("morphs through valid loops, the point moving, to the target seed's exact JSON and URL", async () => {
    await morphField().fill("1.5");
    await morphField().press("Enter");
    const before = await download(app.page, "Export JSON");
    await recordMorph();
    await app.page.getByRole("button", { name: "Morph to next seed", exact: true }).click();
    await expect.poll(async () => (await snapshot(app.page)).seed, { timeout: 10_000 }).not.toBe("morph-from");
    const end = await snapshot(app.page);
    expect(end.morphing).toBe(false);
    const target = end.seed;
    await expect.poll(query).toBe(`?seed=${encodeURIComponent(target).replace(/%20/g, "+")}`);
    const after = await download(app.page, "Export JSON");
    expect(after.text).toBe(toJSON(generate({}, target)));

    const seen = await app.page.evaluate(() => (window as unknown as { morphSeen: Seen[] }).morphSeen);
    const during = seen.filter((s) => s.morphing);
    const frames = [...new Set(during.map((s) => s.json))].filter((j) => j !== before.text);
    expect(frames.length).toBeGreaterThanOrEqual(5);
    for (const json of frames) {
      const parsed = fromJSON(json);
      expect(parsed.problems).toEqual([]);
      expect(parsed.viaPoints).not.toBeNull();
      for (const p of parsed.viaPoints!)
        for (const v of Object.values(p)) expect(Math.abs(v)).toBeLessThanOrEqual(LIMITS.maxViaValue);
      // The frame the page drew is the core's loop through those via points, C² like any other.
      const frame = generate(parsed.params!, parsed.seed!, parsed.viaPoints);
      expect(toJSON(frame)).toBe(json);
      expectC2(buildContour(parsed.viaPoints!, parsed.params!.stepSize));
    }
    // The tracing point kept going: t changed from frame to frame during the morph.
    const times = new Set(during.map((s) => s.t));
    expect(times.size).toBeGreaterThanOrEqual(frames.length / 2);

    // One undo step back to where it started.
    await app.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
    await app.page.keyboard.press("Control+z");
    await expect.poll(query).toBe("?seed=morph-from");
    expect((await download(app.page, "Export JSON")).text).toBe(before.text);
    expect(app.errors).toEqual([]);
  });

  it("is cancelled cleanly by another change of the loop (a new seed)", async () => {
    await morphField().fill("30");
    await morphField().press("Enter");
    await app.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
    await app.page.keyboard.press("m");
    await expect.poll(async () => (await snapshot(app.page)).morphFrames).toBeGreaterThan(0);
    const started = await snapshot(app.page);
    expect(started.morphing).toBe(true);
    await expect.poll(async () => (await snapshot(app.page)).morphFrames).toBeGreaterThan(started.morphFrames + 3);
    await app.page.keyboard.press("n");
    await expect.poll(async () => (await snapshot(app.page)).morphing).toBe(false);
    const seed = (await snapshot(app.page)).seed;
    expect(seed).not.toBe("morph-from");
    await expect
      .poll(async () =>
        app.page.evaluate(() => (window as unknown as { quinticLoops: { json(): string } }).quinticLoops.json()),
      )
      .toBe(toJSON(generate({}, seed)));
    const frames = (await snapshot(app.page)).morphFrames;
    await animationFrames(app.page, 10); // a morph still under way would have shown a frame in each
    expect((await snapshot(app.page)).morphFrames).toBe(frames); // no frame after the cancel
    expect(app.errors).toEqual([]);
  });
});

describe("morph of a large loop (frames built in a worker)", () => {
  it("shows frames from the worker and ends on the target seed's exact JSON", async () => {
    const big = await openApp(browser, `${base}?seed=morph-big&n=400`);
    try {
      const field = big.page
        .locator(".lil-gui .lil-controller", { hasText: "morph time (s)" })
        .first()
        .locator("input");
      await field.fill("5");
      await field.press("Enter");
      await big.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
      await big.page.keyboard.press("m");
      await expect.poll(async () => (await snapshot(big.page)).morphFrames, { timeout: 15_000 }).toBeGreaterThan(1);
      await expect.poll(async () => (await snapshot(big.page)).seed, { timeout: 15_000 }).not.toBe("morph-big");
      const { seed } = await snapshot(big.page);
      await expect.poll(async () => (await snapshot(big.page)).pending, { timeout: 15_000 }).toBe(false);
      const json = await big.page.evaluate(() =>
        (window as unknown as { quinticLoops: { json(): string } }).quinticLoops.json(),
      );
      expect(json).toBe(toJSON(generate({ viaPointCount: 400 }, seed)));
      expect(big.errors).toEqual([]);
    } finally {
      await big.close();
    }
  });
});

describe("<quintic-loop morph>", () => {
  it("cycles through the seeds its own seed gives, reaching each seed's exact loop; bad values warn once and stay still", async () => {
    const page = await openWidgetPage(
      browser,
      base,
      `<quintic-loop id="m" seed="cycle-start" morph="0.6s"></quintic-loop>
      <quintic-loop id="abc" seed="still-one" morph="abc"></quintic-loop>
      <quintic-loop id="neg" seed="still-two" morph="-1s"></quintic-loop>`,
    );
    try {
      const changes = async (id: string) => (await counters(page.page)).changes.filter((c) => c.id === id);
      await expect.poll(async () => (await changes("m")).length, { timeout: 15_000 }).toBeGreaterThanOrEqual(4);
      const seen = await changes("m");
      expect(seen[0].query).toBe("seed=cycle-start");
      for (let k = 1; k < 4; k++) {
        const seed = morphSeedAt("cycle-start", k);
        expect(seen[k].query).toBe(toQuery({}, seed));
        expect(seen[k].json).toBe(toJSON(generate({}, seed)));
      }
      expect(await page.page.$eval("#m", (el) => (el as unknown as { morph: string }).morph)).toBe("0.6s");
      // Turned off, it goes back to the loop its attributes describe, and says so.
      await page.page.$eval("#m", (el) => el.setAttribute("morph", "off"));
      await expect.poll(async () => (await changes("m")).at(-1)?.json).toBe(toJSON(generate({}, "cycle-start")));
      expect((await changes("m")).at(-1)?.query).toBe("seed=cycle-start");

      const warnings = () => page.warnings.filter((w) => w.startsWith("<quintic-loop>") && w.includes("morph="));
      const range = '(allowed: a time from 0.5s to 3600s such as "8s", or off)';
      await expect.poll(() => warnings().length).toBe(2);
      expect(warnings()).toContain(`<quintic-loop>: attribute morph="abc" is not a morph time; using off ${range}`);
      expect(warnings()).toContain(`<quintic-loop>: attribute morph="-1s" is not a morph time; using off ${range}`);
      // Another change re-reads the attributes: the same bad value does not warn again.
      await page.page.$eval("#abc", (el) => el.setAttribute("r", "3"));
      await expect.poll(async () => (await changes("abc")).length).toBe(2);
      // Still drawing, still their own seeds' loops: no cycle started.
      const frames = await frameCount(page.page, "#neg");
      await expect.poll(() => frameCount(page.page, "#neg")).toBeGreaterThan(frames + 5);
      expect(await changes("neg")).toHaveLength(1);
      expect((await changes("abc")).map((c) => c.query)).toEqual(["seed=still-one", "seed=still-one&r=3"]);
      expect(await page.page.$eval("#neg", (el) => (el as unknown as { morph: string }).morph)).toBe("off");
      expect(warnings()).toHaveLength(2);
      expect(page.errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
