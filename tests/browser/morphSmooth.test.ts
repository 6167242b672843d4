// Issue 23, item 6: through a morph the tracing point's t advances smoothly at every n: from
// frame to frame it never jumps and never runs backwards, from the key press until the target's
// own loop is on screen. (How many frames a second the page keeps during a morph is a figure of
// bench/render.ts, not a test.)

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { openApp } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
});

interface Sample {
  t: number;
  period: number;
  morphing: boolean;
  pending: boolean;
  seed: string;
}

/** A seeded Math.random in the page, so that M morphs to the same target seed on every run. */
const SEEDED_RANDOM = `(() => {
  let a = 0x2f6b3c1d;
  Math.random = () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
})()`;

describe("the tracing point through a morph", () => {
  for (const n of [5, 300, 1000]) {
    it(`advances smoothly at n = ${n}: never a jump, never backwards, up to the target's own loop`, async () => {
      const app = await openApp(browser, `${base}?seed=smooth-morph&n=${n}`);
      try {
        const { page } = app;
        await page.addInitScript(SEEDED_RANDOM);
        await page.reload();
        await page.waitForFunction(() => {
          const hooks = (window as unknown as { quinticLoops?: { snapshot(): Sample & { frames: number } } })
            .quinticLoops;
          return hooks !== undefined && hooks.snapshot().frames > 0 && !hooks.snapshot().pending;
        });
        await page.evaluate(() => {
          type Hooks = { snapshot(): Sample };
          const hooks = (window as unknown as { quinticLoops: Hooks }).quinticLoops;
          const seen: Sample[] = [];
          (window as unknown as { seen: Sample[] }).seen = seen;
          const tick = () => {
            const s = hooks.snapshot();
            seen.push({ t: s.t, period: s.period, morphing: s.morphing, pending: s.pending, seed: s.seed });
            const last = seen[seen.length - 1];
            const started = seen.some((x) => x.morphing);
            if (!started || last.morphing || last.pending) requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        });
        await page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
        await page.keyboard.press("m");
        await page.waitForFunction(
          () => {
            const seen = (window as unknown as { seen: Sample[] }).seen;
            const last = seen[seen.length - 1];
            return seen.some((x) => x.morphing) && !last.morphing && !last.pending;
          },
          undefined,
          { timeout: 30_000 },
        );
        const seen = await page.evaluate(() => (window as unknown as { seen: Sample[] }).seen);
        const from = seen.findIndex((s) => s.morphing) - 1;
        const run = seen.slice(Math.max(0, from));
        expect(run.at(-1)!.seed).not.toBe("smooth-morph");
        const period = run[0].period;
        // One frame moves the point at most a tenth of a second of playback: a 12 s lap's 1/120.
        let advanced = 0;
        for (let k = 1; k < run.length; k++) {
          expect(run[k].period).toBe(period);
          const step = (((run[k].t - run[k - 1].t) % period) + period) % period;
          expect(step, `frame ${k}: t ${run[k - 1].t} → ${run[k].t}`).toBeLessThanOrEqual(period / 100);
          advanced += step;
        }
        expect(advanced).toBeGreaterThan(0);
        expect(app.errors).toEqual([]);
      } finally {
        await app.close();
      }
    });
  }
});
