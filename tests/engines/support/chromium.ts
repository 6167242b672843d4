// Chromium: the system build under playwright-core, launched as the browser tests launch it.

import { launchChromium } from "../../browser/support/browser.ts";
import type { Engine } from "./engine.ts";

export async function launchChromiumEngine(): Promise<Engine> {
  const browser = await launchChromium();
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  page.setDefaultTimeout(60_000);
  return {
    name: "chromium",
    version: `Chromium ${browser.version()}`,
    async open(url) {
      await page.goto(url, { waitUntil: "load" });
    },
    evaluate: (expression) => page.evaluate(expression),
    close: () => browser.close(),
  };
}
