// Issue 23, item 5: a loop that cannot be a link (an edit of more than 1 000 via points) never
// leaves the address bar naming another loop. Opening one clears the stale query, a marker on
// the page says the loop is not in the link, and leaving or reloading the page asks first.

import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { drawViaPoints, generate, toJSON } from "../../src/core/index.ts";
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

async function choose(page: Page, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent("filechooser"),
    page.getByRole("button", { name: "Open file…", exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
}

/** An export of 10 000 via points edited by hand: every x moved by one. */
function bigEditedExport(): string {
  const params = { viaPointCount: 10_000 };
  const via = drawViaPoints(params, "big-edit").map((p) => ({ ...p, x: p.x + 1 }));
  return toJSON(generate(params, "big-edit", via));
}

describe("a loop that cannot be a link", () => {
  it("clears the stale query, shows that it is not in the link, and asks before a reload loses it", async () => {
    const app = await openApp(browser, `${base}?seed=other-seed`, { reducedMotion: "reduce" });
    try {
      const { page } = app;
      const marker = page.getByRole("button", { name: /not in the link/i });
      expect(await marker.isVisible()).toBe(false);
      await choose(page, "big.json", bigEditedExport());
      await expect
        .poll(
          () =>
            page.evaluate(
              () =>
                (window as unknown as { quinticLoops: { snapshot(): { seed: string } } }).quinticLoops.snapshot().seed,
            ),
          { timeout: 30_000 },
        )
        .toBe("big-edit");
      // The address bar names no loop rather than the one before.
      await expect.poll(() => page.evaluate(() => location.search)).toBe("");
      await expect.poll(() => marker.isVisible()).toBe(true);
      expect(await page.locator("#toast").innerText()).toContain("a link holds at most 1000");
      // Its button says why, in words.
      await marker.click();
      await expect.poll(() => page.locator("#toast").innerText()).toContain("Export JSON");

      // A reload would lose it: the page asks first (a beforeunload prompt), and staying keeps it.
      const dialogs: string[] = [];
      page.once("dialog", (dialog) => {
        dialogs.push(dialog.type());
        void dialog.dismiss();
      });
      await page.evaluate(() => location.reload()).catch(() => undefined);
      await expect.poll(() => dialogs).toEqual(["beforeunload"]);
      expect((await page.evaluate(() => location.search)) === "").toBe(true);

      // Back to a loop a link can hold: the query names it again and the marker goes.
      await page.locator("#stage-moving").click({ position: { x: 5, y: 300 } });
      await page.keyboard.press("n");
      await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).has("seed"))).toBe(true);
      await expect.poll(() => marker.isVisible()).toBe(false);
      expect(app.errors).toEqual([]);
    } finally {
      await app.close();
    }
  });
});
