// Undo and redo in the real app: every change of the shared document (panel fields, new seeds)
// goes back exactly, from the keyboard and from the panel's buttons, and the URL and the exported
// JSON follow.

import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { launchChromium } from "./support/browser.ts";
import { download, openApp, snapshot, type OpenedPage } from "./support/page.ts";

const base = inject("baseURL");
let browser: Browser;
let app: OpenedPage;

beforeAll(async () => {
  browser = await launchChromium();
  app = await openApp(browser, `${base}?seed=undo-test`);
});
afterAll(async () => {
  await app?.close();
  await browser?.close();
});

const query = () => app.page.evaluate(() => location.search);
const field = (name: string) =>
  app.page.locator(".lil-gui .lil-controller", { hasText: name }).first().locator("input");

describe("undo and redo", () => {
  it("go back through panel changes and new seeds, to the same JSON bytes", async () => {
    const original = await download(app.page, "Export JSON");
    await field("VIA_POINT_COUNT").fill("9");
    await field("VIA_POINT_COUNT").press("Enter");
    await expect.poll(query).toBe("?seed=undo-test&n=9");
    await app.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
    await app.page.keyboard.press("n");
    await expect.poll(async () => (await snapshot(app.page)).seed).not.toBe("undo-test");

    await app.page.keyboard.press("Control+z");
    await expect.poll(query).toBe("?seed=undo-test&n=9");
    expect(await field("seed").inputValue()).toBe("undo-test");
    await app.page.keyboard.press("Control+z");
    await expect.poll(query).toBe("?seed=undo-test");
    expect(await field("VIA_POINT_COUNT").inputValue()).toBe("5");
    const undone = await download(app.page, "Export JSON");
    expect(undone.bytes.equals(original.bytes)).toBe(true);

    await app.page.keyboard.press("Control+Shift+z");
    await expect.poll(query).toBe("?seed=undo-test&n=9");
    await app.page.getByRole("button", { name: "Undo (Ctrl+Z)" }).click();
    await expect.poll(query).toBe("?seed=undo-test");
    await app.page.getByRole("button", { name: "Redo (Ctrl+Shift+Z)" }).click();
    await expect.poll(query).toBe("?seed=undo-test&n=9");
    // Focus is still on the panel's Redo button: Ctrl/⌘ shortcuts work there too.
    await app.page.keyboard.press("Control+y"); // the new seed again
    await expect.poll(async () => (await snapshot(app.page)).seed).not.toBe("undo-test");
    await app.page.keyboard.press("Control+y");
    await expect.poll(() => app.page.locator("#toast").textContent()).toContain("Nothing to redo");
    await app.page.keyboard.press("Control+z");
    await expect.poll(query).toBe("?seed=undo-test&n=9");
    expect(app.errors).toEqual([]);
  });

  it("leave a text field's own undo alone", async () => {
    await field("VIA_POINT_COUNT").fill("11");
    await field("VIA_POINT_COUNT").press("Enter");
    await expect.poll(query).toBe("?seed=undo-test&n=11");
    await field("seed").fill("typed-but-not-entered");
    await app.page.keyboard.press("Control+z");
    expect((await snapshot(app.page)).seed).toBe("undo-test");
    // Had the app undone, the document would be n = 9 now, and its URL written after the debounce.
    // A change made after it and one undo of the app's must come back to n = 11, in a later write.
    await field("seed").fill("undo-later");
    await field("seed").press("Enter");
    await expect.poll(query).toBe("?seed=undo-later&n=11");
    await app.page.locator("#stage-moving").click({ position: { x: 500, y: 300 } });
    await app.page.keyboard.press("Control+z");
    await expect.poll(query).toBe("?seed=undo-test&n=11");
    expect((await snapshot(app.page)).seed).toBe("undo-test");
  });
});
