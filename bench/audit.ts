// Lighthouse 12 (mobile preset: a mid-range phone, simulated slow 4G and 4× CPU slowdown) on the
// production build, served as a static host serves it (gzip, the strict CSP on the pages), for
// the app, embed.html and embed-demo.html. Prints the scores and the metrics that feed them, and
// writes bench/results/lighthouse.json. Each page is audited RUNS times; the median score is kept,
// since Lighthouse's simulated timings wander by a few points from run to run.
//
//   npm run audit

import { launch } from "chrome-launcher";
import lighthouse, { type Result } from "lighthouse";
import { buildApp, buildWidget, serveUnder } from "../tests/browser/support/server.ts";
import { STRICT_CSP } from "../tests/browser/support/subpath.ts";
import { writeResults } from "./results.ts";

const PAGES = ["", "embed.html", "embed-demo.html"];
const CATEGORIES = ["performance", "accessibility", "best-practices", "seo"] as const;
const METRICS = [
  "first-contentful-paint",
  "largest-contentful-paint",
  "total-blocking-time",
  "cumulative-layout-shift",
  "speed-index",
] as const;
const RUNS = Number(process.env.AUDIT_RUNS ?? 3);
const TARGETS: Record<(typeof CATEGORIES)[number], number> = {
  performance: 0.95,
  accessibility: 1,
  "best-practices": 1,
  seo: 0.95,
};

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

interface PageResult {
  page: string;
  scores: Record<string, number>;
  metricsMs: Record<string, number>;
  /** Audits that lost points, with their titles: what to look at when a score drops. */
  failing: string[];
}

async function main(): Promise<void> {
  await buildApp();
  await buildWidget();
  const served = await serveUnder({
    compress: true,
    headers: (file) => (file.endsWith(".html") ? { "content-security-policy": STRICT_CSP } : {}),
  });
  const chrome = await launch({
    chromePath: process.env.CHROME_PATH ?? "/usr/bin/chromium",
    chromeFlags: ["--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run"],
  });
  const results: PageResult[] = [];
  try {
    for (const page of PAGES) {
      const runs: Result[] = [];
      for (let i = 0; i < RUNS; i++) {
        const result = await lighthouse(`${served.url}${page}`, {
          port: chrome.port,
          output: "json",
          logLevel: "error",
          onlyCategories: [...CATEGORIES],
        });
        if (!result) throw new Error(`Lighthouse gave no result for ${page || "index.html"}`);
        runs.push(result.lhr);
      }
      const scores = Object.fromEntries(
        CATEGORIES.map((c) => [c, median(runs.map((lhr) => lhr.categories[c]?.score ?? 0))]),
      );
      const metricsMs = Object.fromEntries(
        METRICS.map((m) => [
          m,
          Math.round(median(runs.map((lhr) => lhr.audits[m]?.numericValue ?? NaN)) * 1000) / 1000,
        ]),
      );
      const last = runs[runs.length - 1];
      const failing = Object.values(last.audits)
        .filter(
          (a) =>
            a.score !== null && a.score < 1 && a.scoreDisplayMode !== "informative" && a.scoreDisplayMode !== "manual",
        )
        .map((a) => `${a.id} (${a.score}): ${a.title}`);
      results.push({ page: page || "index.html", scores, metricsMs, failing });
    }
  } finally {
    await chrome.kill();
    await served.close();
  }

  console.table(
    results.map((r) => ({
      page: r.page,
      ...r.scores,
      "FCP ms": Math.round(r.metricsMs["first-contentful-paint"]),
      "LCP ms": Math.round(r.metricsMs["largest-contentful-paint"]),
      "TBT ms": Math.round(r.metricsMs["total-blocking-time"]),
      CLS: r.metricsMs["cumulative-layout-shift"],
    })),
  );
  for (const r of results) if (r.failing.length > 0) console.log(`${r.page}: ${r.failing.join("; ")}`);
  const missed = results.flatMap((r) =>
    CATEGORIES.filter((c) => r.scores[c] < TARGETS[c]).map((c) => `${r.page} ${c} ${r.scores[c]} < ${TARGETS[c]}`),
  );
  console.log(missed.length === 0 ? "Every target met." : `Missed: ${missed.join("; ")}`);

  writeResults("lighthouse", {
    date: new Date().toISOString(),
    lighthouse: "12.2.3",
    preset: "mobile",
    runs: RUNS,
    targets: TARGETS,
    results,
  });
}

main().catch((error: unknown) => {
  console.error(error);
  process.exitCode = 1;
});
