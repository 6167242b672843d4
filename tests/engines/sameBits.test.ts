// SPEC's promise of the same contour, to the last bit, in every browser and in Node: for each
// query, the app's Export JSON (window.quinticLoops.json()) and the JSON of a <quintic-loop>'s
// contour-change event, in Chromium, Firefox and WebKit, against Node's toJSON(generate(...)) of
// parseQuery of the same query. The table of queries × engines is printed and, after a run of all
// three engines with RECORD_ENGINES=1, written to bench/results/engines.json.
//
// ENGINES=chromium,firefox (a comma-separated subset) limits the run; CI runs all three.

import { mkdir, writeFile } from "node:fs/promises";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, inject, it } from "vitest";
import { generate, generateTrack, parseQuery, toJSON, toQuery } from "../../src/core/index.ts";
import { ROOT } from "../browser/support/server.ts";
import { launchChromiumEngine } from "./support/chromium.ts";
import { ENGINE_NAMES, within, type Engine, type EngineName } from "./support/engine.ts";
import { launchFirefoxEngine } from "./support/firefox.ts";
import { WIDGET_PAGE } from "./support/globalSetup.ts";
import { appScript, hashText, widgetScript, type Digest } from "./support/pageScripts.ts";
import { ENGINE_QUERIES, type EngineQuery } from "./support/queries.ts";
import { launchWebKitEngine } from "./support/webkit.ts";

const base = inject("enginesURL");

const LAUNCH: Record<EngineName, () => Promise<Engine>> = {
  chromium: launchChromiumEngine,
  firefox: launchFirefoxEngine,
  webkit: launchWebKitEngine,
};

const engines: EngineName[] = (process.env.ENGINES ?? ENGINE_NAMES.join(","))
  .split(",")
  .map((name) => name.trim())
  .filter((name): name is EngineName => (ENGINE_NAMES as readonly string[]).includes(name));

type Surface = "app" | "widget";
type Verdict = "ok" | "mismatch" | "error";

interface Cell {
  verdict: Verdict;
  ms?: number;
  /** What differed or failed. */
  note?: string;
}

interface Expected {
  json: string;
  hash: string;
  query: string;
}

const expected = new Map<string, Expected>();
for (const { query } of ENGINE_QUERIES) {
  const parsed = parseQuery(query);
  // A track's query: the track rule's draw, its JSON with the track object (docs/tracks.md).
  const generated =
    parsed.track === null
      ? generate(parsed.params, parsed.seed!, parsed.viaPoints)
      : generateTrack(parsed.params, parsed.seed!, parsed.track);
  const json = toJSON(generated);
  const canonical = toQuery(parsed.params, parsed.seed!, parsed.viaPoints, { track: parsed.track });
  expected.set(query, { json, hash: hashText(json), query: canonical });
}

const cells = new Map<string, Cell>();
const versions: Partial<Record<EngineName, string>> = {};
const cellKey = (engine: EngineName, surface: Surface, query: string) => `${engine}|${surface}|${query}`;

/** Where two texts first differ, for a readable failure. */
function firstDifference(a: string, b: string): string {
  let i = 0;
  while (i < a.length && i < b.length && a[i] === b[i]) i++;
  return `first difference at ${i}: browser ${JSON.stringify(a.slice(i, i + 40))} vs Node ${JSON.stringify(b.slice(i, i + 40))}`;
}

function judge(got: Digest, want: Expected): Cell {
  if (got.length === want.json.length && got.hash === want.hash) return { verdict: "ok", ms: got.ms };
  const where = got.text !== null ? firstDifference(got.text, want.json) : "text too long to return";
  return {
    verdict: "mismatch",
    ms: got.ms,
    note: `length ${got.length} vs ${want.json.length}, hash ${got.hash} vs ${want.hash}; ${where}`,
  };
}

async function check(engine: EngineName, surface: Surface, { query }: EngineQuery, run: () => Promise<Digest>) {
  const key = cellKey(engine, surface, query);
  cells.set(key, { verdict: "error", note: "did not finish" });
  const started = Date.now();
  try {
    const got = await within(90_000, `${engine} ${surface} ${query}`, run());
    const cell = judge(got, expected.get(query)!);
    cells.set(key, { ...cell, ms: Date.now() - started });
    expect(cell.note ?? "").toBe("");
    expect(cell.verdict).toBe("ok");
    if (surface === "widget") expect(got.query).toBe(expected.get(query)!.query);
  } catch (error) {
    const cell = cells.get(key)!;
    if (cell.verdict === "error") cell.note = String((error as Error).message ?? error).split("\n")[0];
    throw error;
  }
}

const sleep = (ms: number) => new Promise((done) => setTimeout(done, ms));

/**
 * Loads `url` and waits until `ready` holds in the new document. The old document is marked
 * first: a driver may return from a navigation while the previous page still answers (WebKit
 * once read the previous query's JSON that way), so "ready" must also mean "not the old page".
 */
async function openFresh(engine: Engine, url: string, ready: string): Promise<void> {
  await engine.evaluate("void (window.__enginesOldPage = true)").catch(() => undefined);
  await engine.open(url);
  const limit = Date.now() + 60_000;
  for (;;) {
    const fresh = await engine
      .evaluate<boolean>(`window.__enginesOldPage === undefined && Boolean(${ready})`)
      .catch(() => false); // a script cut short by the navigation: ask again
    if (fresh) return;
    if (Date.now() > limit) throw new Error(`${url} did not become ready: ${ready}`);
    await sleep(25);
  }
}

const APP_READY = `window.quinticLoops && typeof window.quinticLoops.json === "function"`;
const WIDGET_READY = `customElements.get("quintic-loop") !== undefined`;

for (const name of engines) {
  describe(name, () => {
    let engine: Engine | undefined;
    let widgetOpen = false;
    beforeAll(async () => {
      engine = await within(90_000, `launching ${name}`, LAUNCH[name]());
      versions[name] = engine.version;
    }, 120_000);
    afterAll(async () => {
      await engine?.close();
    });

    for (const item of ENGINE_QUERIES) {
      it(`app: ${item.label}`, () =>
        check(name, "app", item, async () => {
          if (engine === undefined) throw new Error(`${name} did not start`);
          widgetOpen = false;
          await openFresh(engine, `${base}?${encodeURI(item.query)}`, APP_READY);
          return engine.evaluate<Digest>(appScript());
        }));
    }
    for (const item of ENGINE_QUERIES) {
      it(`widget: ${item.label}`, () =>
        check(name, "widget", item, async () => {
          if (engine === undefined) throw new Error(`${name} did not start`);
          if (!widgetOpen) {
            await openFresh(engine, `${base}${WIDGET_PAGE}`, WIDGET_READY);
            widgetOpen = true;
          }
          return engine.evaluate<Digest>(widgetScript(item.query));
        }));
    }
  });
}

/** The queries × engines table, one column per engine and surface. */
function table(): string {
  const columns = engines.flatMap((engine) => (["app", "widget"] as const).map((surface) => ({ engine, surface })));
  const lines = [
    `| query | ${columns.map((c) => `${c.engine} ${c.surface}`).join(" | ")} |`,
    `| --- | ${columns.map(() => "---").join(" | ")} |`,
  ];
  for (const { label, query } of ENGINE_QUERIES) {
    const row = columns.map((c) => cells.get(cellKey(c.engine, c.surface, query))?.verdict ?? "not run");
    lines.push(`| ${label} | ${row.join(" | ")} |`);
  }
  return lines.join("\n");
}

afterAll(async () => {
  const markdown = table();
  const results = {
    command: "npx vitest run --project engines",
    when: new Date().toISOString(),
    engines: engines.map((engine) => ({ engine, version: versions[engine] ?? "did not start" })),
    queries: ENGINE_QUERIES.map(({ label, query }) => ({
      label,
      query,
      nodeJsonLength: expected.get(query)!.json.length,
      nodeHash: expected.get(query)!.hash,
      results: Object.fromEntries(
        engines.map((engine) => [
          engine,
          {
            app: cells.get(cellKey(engine, "app", query)) ?? { verdict: "not run" },
            widget: cells.get(cellKey(engine, "widget", query)) ?? { verdict: "not run" },
          },
        ]),
      ),
    })),
    table: markdown.split("\n"),
  };
  // Only a run of all three engines, and only when asked (RECORD_ENGINES=1): a plain npm test
  // leaves the working tree as it found it.
  if (engines.length === ENGINE_NAMES.length && process.env.RECORD_ENGINES === "1") {
    const dir = join(ROOT, "bench/results");
    await mkdir(dir, { recursive: true });
    await writeFile(join(dir, "engines.json"), `${JSON.stringify(results, null, 2)}\n`);
  }
  console.log(`\n${results.engines.map((e) => `${e.engine}: ${e.version}`).join(", ")}\n\n${markdown}\n`);
});
