// Firefox: Debian's firefox-esr, driven over WebDriver BiDi by puppeteer-core.

import puppeteer from "puppeteer-core";
import { requireExecutable, type Engine } from "./engine.ts";

export const FIREFOX_PATH = process.env.FIREFOX_PATH ?? "/usr/bin/firefox-esr";

export async function launchFirefoxEngine(): Promise<Engine> {
  requireExecutable(FIREFOX_PATH, "firefox-esr");
  const browser = await puppeteer.launch({
    browser: "firefox",
    executablePath: FIREFOX_PATH,
    protocol: "webDriverBiDi",
    headless: true,
    defaultViewport: { width: 1280, height: 800 },
    timeout: 60_000,
  });
  try {
    const page = await browser.newPage();
    page.setDefaultTimeout(60_000);
    return {
      name: "firefox",
      version: (await browser.version()).replace(/^firefox\//, "Firefox "),
      async open(url) {
        await page.goto(url, { waitUntil: "load" });
      },
      evaluate: <T>(expression: string) => page.evaluate(expression) as Promise<T>,
      close: () => browser.close(),
    };
  } catch (error) {
    await browser.close();
    throw error;
  }
}
