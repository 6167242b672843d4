// The package as a consumer gets it: `npm pack` (which builds lib/), then, in a temporary
// project, an install from the tarball alone, offline, and every way in: plain Node (ESM, and
// require() of it), the widget imported where there is no DOM, strict TypeScript under nodenext,
// bundler and node10, the CLI from node_modules/.bin, Vite builds (tree-shaken), Chromium with no
// bundler and no import map, and the README's library section run as it is written.

import { execFile } from "node:child_process";
import { createHash } from "node:crypto";
import {
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  readdirSync,
  rmSync,
  statSync,
  writeFileSync,
} from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { promisify } from "node:util";
import { gzipSync } from "node:zlib";
import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { generate, toJSON, toQuery, toSVG } from "../../src/core/index.ts";
import { launchChromium } from "../browser/support/browser.ts";
import { ROOT } from "../support/cli.ts";
import { CORE_PAGE, IDS, drawn, readWidget, widgetPage } from "./support/pages.ts";
import { codeBlocks, readme, section } from "./support/readme.ts";
import { serveFolder, type StaticServer } from "./support/staticServer.ts";

const exec = promisify(execFile);
const pkg = JSON.parse(readFileSync(join(ROOT, "package.json"), "utf8")) as {
  name: string;
  version: string;
  dependencies?: Record<string, string>;
};
const TARBALL = `${pkg.name}-${pkg.version}.tgz`;
let dir = "";
let app = "";
let installed = "";
let packed: string[] = [];
/** gzip -9 of the entry of a Vite app importing the widget (the bundler test measures it). */
let viteWidgetGzip = 0;

const node = (args: string[], cwd = app) => exec(process.execPath, args, { cwd, timeout: 120_000 });
const npm = (args: string[], cwd: string) =>
  exec("npm", [...args, "--no-audit", "--no-fund", "--loglevel=error"], { cwd, timeout: 180_000 });
const vite = (cwd: string) => node([join(ROOT, "node_modules/vite/bin/vite.js"), "build", "--logLevel", "error"], cwd);
const expected = () => toJSON(generate({ viaPointCount: 7 }, "misty-heron-42"));

/** Every file under `folder`, relative to it. */
function filesUnder(folder: string): string[] {
  return readdirSync(folder, { recursive: true, encoding: "utf8" }).filter((f) => statSync(join(folder, f)).isFile());
}

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), "quintic-package-"));
  // What prepack does for a real `npm pack`, done apart, so that the pack's stdout is its JSON
  // report alone: a build's log (coloured where the CI forces colour) has brackets of its own.
  await npm(["run", "build:lib"], ROOT);
  const { stdout } = await npm(["pack", "--json", "--ignore-scripts", "--pack-destination", dir], ROOT);
  const report = JSON.parse(stdout) as { files: { path: string }[] }[];
  packed = report[0].files.map((f) => f.path).sort();

  // The install is offline, from the tarball alone: the package has no dependencies, so the
  // consumer's lock names only it, by the tarball's integrity.
  app = join(dir, "app");
  mkdirSync(app);
  const spec = `file:../${TARBALL}`;
  const integrity = `sha512-${createHash("sha512")
    .update(readFileSync(join(dir, TARBALL)))
    .digest("base64")}`;
  const manifest = { name: "consumer", private: true, type: "module", dependencies: { [pkg.name]: spec } };
  writeFileSync(join(app, "package.json"), JSON.stringify(manifest, null, 2));
  const consumerLock = {
    name: "consumer",
    lockfileVersion: 3,
    requires: true,
    packages: {
      "": { name: "consumer", dependencies: { [pkg.name]: spec } },
      [`node_modules/${pkg.name}`]: {
        version: pkg.version,
        resolved: spec,
        integrity,
        license: "MIT",
        bin: { "quintic-loops": "lib/cli.js" },
      },
    },
  };
  writeFileSync(join(app, "package-lock.json"), JSON.stringify(consumerLock, null, 2));
  await npm(["ci", "--offline"], app);
  installed = join(app, "node_modules", pkg.name);
}, 300_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

describe("the packed tarball", () => {
  it("ships lib/, the standalone widget, docs/format.md and docs/tracks.md, the licence, the README and package.json, nothing of src/ or the site", () => {
    for (const file of ["LICENSE", "README.md", "package.json", "docs/format.md", "docs/tracks.md"])
      expect(packed).toContain(file);
    for (const file of ["lib/index.js", "lib/widget.js", "lib/cli.js", "lib/cli-worker.js"])
      expect(packed).toContain(file);
    expect(packed).toContain("lib/standalone/quintic-loop.js");
    expect(packed).toContain("lib/standalone/quintic-loop-record.js");
    expect(packed).toContain("lib/types/core/index.d.ts");
    expect(packed).toContain("lib/types/widget/index.d.ts");
    const others = packed.filter(
      (f) =>
        !f.startsWith("lib/") &&
        !["LICENSE", "README.md", "package.json", "docs/format.md", "docs/tracks.md"].includes(f),
    );
    expect(others).toEqual([]);
    expect(packed.filter((f) => /\.ts$/.test(f) && !f.endsWith(".d.ts"))).toEqual([]);
  });

  it("is version 0.3.0 with no dependencies: nothing but itself is installed", () => {
    expect(pkg.version).toBe("0.3.0");
    expect(pkg.dependencies ?? {}).toEqual({});
    const present = readdirSync(join(app, "node_modules")).filter((name) => !name.startsWith("."));
    expect(present).toEqual([pkg.name]);
  });

  it("imports nothing by a bare name in lib/ outside the CLI: a browser resolves every import as it is", () => {
    const bare: string[] = [];
    const lib = join(installed, "lib");
    // lib/cli.js, lib/cli-worker.js and lib/cli/ are the command, which runs in Node only.
    const files = filesUnder(lib).filter((f) => f.endsWith(".js") && !f.startsWith("cli"));
    expect(files).toEqual(
      expect.arrayContaining(["index.js", "widget.js", "core/params/arc4.js", "standalone/quintic-loop.js"]),
    );
    // Static imports and re-exports, import(), and bare `import "x"`; minified code quotes with backticks too.
    const imports =
      /(?:^|[;}\s])(?:import|export)\b[^;'"`]*?\bfrom\s*["'`]([^"'`]+)["'`]|\bimport\s*\(\s*["'`]([^"'`]+)["'`]\s*\)|(?:^|[;}\s])import\s*["'`]([^"'`]+)["'`]/gm;
    for (const file of files) {
      for (const m of readFileSync(join(lib, file), "utf8").matchAll(imports)) {
        const spec = m[1] ?? m[2] ?? m[3];
        if (!spec.startsWith("./") && !spec.startsWith("../")) bare.push(`${file}: ${spec}`);
      }
    }
    expect(bare).toEqual([]);
  });
});

describe("a consumer in Node", () => {
  it("imports the core in an ESM script, with the repository's output, and no deep imports", async () => {
    writeFileSync(
      join(app, "use.mjs"),
      `import { generate, toJSON, toSVG, toQuery, PARAM_SPECS, parseQuery } from "quintic-loops";
const g = generate({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42");
const link = parseQuery("https://example.org/loops/?seed=misty-heron-42&n=7");
let unknown = "";
try { generate({ n: 7 }, "s"); } catch (e) { unknown = e.message; }
process.stdout.write(JSON.stringify({ json: toJSON(g), svg: toSVG(g.contour), query: toQuery(g.params, g.seed), keys: PARAM_SPECS.map((s) => s.key), seed: link.seed, unknown }));
let blocked = false;
try { await import("quintic-loops/lib/index.js"); } catch (e) { blocked = e.code === "ERR_PACKAGE_PATH_NOT_EXPORTED"; }
if (!blocked) process.exitCode = 3;
`,
    );
    const { stdout } = await node(["use.mjs"]);
    const out = JSON.parse(stdout) as Record<string, unknown>;
    const g = generate({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42");
    expect(out.json).toBe(toJSON(g));
    expect(out.svg).toBe(toSVG(g.contour));
    expect(out.query).toBe(toQuery(g.params, g.seed));
    expect(out.keys).toEqual(["n", "r", "T", "x0", "x1", "y0", "y1", "v", "a"]);
    expect(out.seed).toBe("misty-heron-42");
    expect(out.unknown).toBe("unknown parameter n; did you mean viaPointCount (n in a link)?");
  });

  it("require()s the core and the widget from CommonJS (Node's require of ES modules), with the same output", async () => {
    writeFileSync(
      join(app, "use.cjs"),
      `const core = require("quintic-loops");
const widget = require("quintic-loops/widget");
const g = core.generate({ viaPointCount: 7 }, "misty-heron-42");
process.stdout.write(JSON.stringify({ json: core.toJSON(g), tag: widget.TAG, element: typeof widget.QuinticLoopElement }));
`,
    );
    const { stdout } = await node(["--no-warnings", "use.cjs"]);
    expect(JSON.parse(stdout)).toEqual({ json: expected(), tag: "quintic-loop", element: "function" });
  });

  it("imports the widget where there is no DOM without throwing, and defines nothing", async () => {
    writeFileSync(
      join(app, "ssr.mjs"),
      `const widget = await import("quintic-loops/widget");
process.stdout.write(JSON.stringify({ keys: Object.keys(widget).sort(), dom: typeof HTMLElement, registry: typeof customElements }));
`,
    );
    const { stdout, stderr } = await node(["ssr.mjs"]);
    expect(stderr).toBe("");
    expect(JSON.parse(stdout)).toEqual({
      keys: ["QuinticLoopElement", "TAG"],
      dom: "undefined",
      registry: "undefined",
    });
  });

  it("runs the CLI from node_modules/.bin, whose --help points at the shipped docs/format.md", async () => {
    const bin = join(app, "node_modules/.bin/quintic-loops");
    const opts = { cwd: app, timeout: 60_000 };
    const [version, one, batch, help] = await Promise.all([
      exec(bin, ["--version"], opts),
      exec(bin, ["generate", "--seed", "misty-heron-42", "--n", "7"], opts),
      exec(bin, ["batch", "-c", "40", "-p", "pkg", "-o", "-", "-j", "2", "-q"], opts),
      exec(bin, ["generate", "--help"], opts),
    ]);
    expect(version.stdout).toBe(`${pkg.version}\n`);
    expect(one.stdout).toBe(expected());
    const lines = batch.stdout.trim().split("\n");
    expect(lines).toHaveLength(40);
    expect(lines[39]).toBe(JSON.stringify(JSON.parse(toJSON(generate({}, "pkg-39")))));
    const doc = /described in docs\/format\.md:\n {2}(\S+)\n/.exec(help.stdout)?.[1];
    expect(doc).toBe(join(installed, "docs/format.md"));
    expect(existsSync(doc!)).toBe(true);
  });
});

describe("a strict TypeScript consumer", () => {
  const CONSUMER = `import { generate, toJSON, toTrajectoryCSV, parseQuery, LIMITS, PARAM_SPECS, type ContourParams, type Generated } from "quintic-loops";
import { QuinticLoopElement, TAG, type ContourChangeDetail } from "quintic-loops/widget";
const params: Partial<ContourParams> = { viaPointCount: 7 };
const g: Generated = generate(params, "s");
export const text: string = toJSON(g) + toTrajectoryCSV(g, { count: 10, by: "time" });
export const n: number = g.contour.length + PARAM_SPECS.length + parseQuery("seed=a").params.viaPointCount + LIMITS.maxViaPoints;
export const element: QuinticLoopElement | null = document.querySelector(TAG);
export const made = document.createElement("quintic-loop");
made.via = [{ x: 0, y: 0, vx: 1, vy: 0, ax: 0, ay: 0 }];
made.morph = "8s";
made.n = 7;
made.addEventListener("contour-change", (e) => {
  const detail: ContourChangeDetail = e.detail;
  console.log(detail.json, e.detail.query);
});
// @ts-expect-error: generate wants a seed
generate({});
// @ts-expect-error: a link's key is not a parameter's name
generate({ n: 7 }, "s");
// @ts-expect-error: the exported tables are read-only
LIMITS.maxViaPoints = 5;
// @ts-expect-error: a contour's fields are read-only
g.contour.length = 1;
// @ts-expect-error: mode is "trail" or "pen"
made.mode = "brush";
`;
  const resolutions: [string, Record<string, string>][] = [
    ["nodenext", { module: "nodenext", moduleResolution: "nodenext" }],
    ["bundler", { module: "esnext", moduleResolution: "bundler" }],
    ["node10", { module: "esnext", moduleResolution: "node10" }],
  ];

  it.each(resolutions)(
    "type-checks under moduleResolution %s against the shipped declarations",
    async (name, resolution) => {
      const folder = join(app, `types-${name}`);
      mkdirSync(folder, { recursive: true });
      writeFileSync(join(folder, "consumer.ts"), CONSUMER);
      const options = {
        strict: true,
        target: "es2022",
        lib: ["es2022", "dom", "dom.iterable"],
        types: [],
        skipLibCheck: false,
        noEmit: true,
        ...resolution,
      };
      writeFileSync(
        join(folder, "tsconfig.json"),
        JSON.stringify({ compilerOptions: options, files: ["consumer.ts"] }),
      );
      const tsc = join(ROOT, "node_modules/typescript/bin/tsc");
      const result = await node([tsc, "-p", folder]).catch((error: { stdout: string }) => error);
      expect(result.stdout).toBe("");
    },
    180_000,
  );
});

describe("a bundler", () => {
  /** A one-page Vite project importing `source`; its entry bundle's text. */
  async function bundle(name: string, source: string): Promise<string> {
    const site = join(app, name);
    mkdirSync(site);
    writeFileSync(
      join(site, "index.html"),
      `<!doctype html>\n<html><body><script type="module" src="./main.js"></script></body></html>\n`,
    );
    writeFileSync(join(site, "main.js"), source);
    await vite(site);
    const html = readFileSync(join(site, "dist/index.html"), "utf8");
    const entry = readdirSync(join(site, "dist/assets")).filter((f) => f.endsWith(".js") && html.includes(f));
    expect(entry).toHaveLength(1);
    return readFileSync(join(site, "dist/assets", entry[0]), "utf8");
  }

  it("builds a minimal Vite project importing quintic-loops/widget into one entry file", async () => {
    const text = await bundle(
      "site",
      `import { TAG } from "quintic-loops/widget";\nimport { toQuery } from "quintic-loops";\nconsole.log(TAG, toQuery({ viaPointCount: 7 }, "s"));\n`,
    );
    expect(text).toContain("quintic-loop");
    expect(text).toContain("customElements");
    viteWidgetGzip = gzipSync(text, { level: 9 }).length;
    expect(text).not.toMatch(/(\bfrom|\bimport)\s*["'`]\.{1,2}\//);
  }, 180_000);

  it("keeps only what is imported: FORMAT_VERSION alone brings no generator, no table", async () => {
    const [constant, full] = await Promise.all([
      bundle("shake-constant", `import { FORMAT_VERSION } from "quintic-loops";\nconsole.log(FORMAT_VERSION);\n`),
      bundle(
        "shake-full",
        `import { generate, randomSeedWord, toJSON } from "quintic-loops";\nconsole.log(toJSON(generate({}, randomSeedWord())));\n`,
      ),
    ]);
    // The controls: the seed words and the parameter table are in a bundle that uses them.
    expect(full).toContain("zephyr");
    expect(full).toContain("VIA_POINT_COUNT");
    expect(constant).not.toContain("zephyr");
    expect(constant).not.toContain("VIA_POINT_COUNT");
    // Vite's module-preload helper (about 0.6 KB) and `console.log(1)`: nothing of the core's.
    expect(gzipSync(constant).length).toBeLessThan(600);
    expect(gzipSync(full).length).toBeGreaterThan(8_000);
  }, 180_000);
});

describe("Chromium with no bundler and no import map", () => {
  let browser: Browser;
  let server: StaticServer;

  beforeAll(async () => {
    mkdirSync(join(app, "web"), { recursive: true });
    writeFileSync(join(app, "web/core.html"), CORE_PAGE);
    writeFileSync(join(app, "web/widget.html"), widgetPage("/node_modules/quintic-loops/lib/widget.js"));
    writeFileSync(
      join(app, "web/standalone.html"),
      widgetPage("/node_modules/quintic-loops/lib/standalone/quintic-loop.js"),
    );
    [browser, server] = await Promise.all([launchChromium(), serveFolder(app)]);
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  /** A page of web/ in a context with reduced motion, and its errors. */
  async function open(name: string) {
    const context = await browser.newContext({ reducedMotion: "reduce" });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on("pageerror", (e) => errors.push(e.message));
    page.on("console", (m) => (m.type() === "error" ? errors.push(m.text()) : undefined));
    page.on("requestfailed", (r) => errors.push(`failed: ${r.url()}`));
    await page.goto(`${server.url}web/${name}.html`);
    return { page, errors, close: () => context.close() };
  }

  it("runs lib/index.js in a module script: the same JSON as Node, a whole link read", async () => {
    const { page, errors, close } = await open("core");
    try {
      await page.waitForFunction(() => "__core" in window, undefined, { timeout: 30_000 });
      const core = await page.evaluate(() => (window as unknown as { __core: Record<string, unknown> }).__core);
      expect(core).toEqual({ fv: 1, seed: "misty-heron-42", json: expected() });
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  });

  for (const [name, file] of [
    ["lib/widget.js", "widget"],
    ["lib/standalone/quintic-loop.js", "standalone"],
  ] as const) {
    it(`defines <quintic-loop> from ${name}: its JSON is Node's, no app link without app-url, a paused pen shows the loop`, async () => {
      const { page, errors, close } = await open(file);
      try {
        await drawn(page, IDS);
        const [pen, still, linked] = await Promise.all(IDS.map((id) => readWidget(page, id)));
        // Paused by autoplay="off" and by reduced motion: the pen's layer holds the loop, not nothing.
        expect(pen).toMatchObject({ defined: true, playing: false, appLink: null, linkHidden: true });
        expect(still).toMatchObject({ playing: false, appLink: null });
        expect(pen.curvePixels).toBeGreaterThan(300);
        expect(still.curvePixels).toBeGreaterThan(300);
        expect(linked).toMatchObject({ appLink: "https://example.org/loops/?seed=misty-heron-42", linkHidden: false });
        const changes = await page.evaluate(
          () => (window as unknown as { __changes: { id: string; json: string; query: string }[] }).__changes,
        );
        const penChange = changes.find((c) => c.id === "pen");
        expect(penChange?.query).toBe("seed=misty-heron-42&n=7");
        expect(penChange?.json).toBe(expected());
        expect(errors).toEqual([]);
        expect(server.log.filter((r) => r.status !== 200)).toEqual([]);
      } finally {
        await close();
      }
    });
  }
});

describe("the README", () => {
  it("runs its library section's code blocks as they are written, against the installed package", async () => {
    const blocks = codeBlocks(section(readme(ROOT), "Library use"), "js");
    expect(blocks.length).toBeGreaterThanOrEqual(2);
    for (const [k, block] of blocks.entries()) {
      const file = join(app, `readme-${k}.mjs`);
      writeFileSync(file, block);
      await expect(node([file]), `block ${k}:\n${block}`).resolves.toMatchObject({ stderr: "" });
    }
  }, 120_000);

  it("states the widget's gzipped sizes as they are: the standalone file (within 3%), in a Vite app (within 10%)", () => {
    const text = readme(ROOT);
    const stated = /`lib\/standalone\/quintic-loop\.js`\s+\((\d+\.\d)\s+KB\s+gzipped\)/.exec(text);
    const table =
      /`widget\/quintic-loop\.js` +\| one ES module that defines `<quintic-loop>` \((\d+\.\d) KB gzipped/.exec(text);
    const vite = /`import "quintic-loops\/widget"` \(about (\d+) KB gzipped\s+added to a Vite app's entry/.exec(text);
    expect(stated).not.toBeNull();
    expect(table?.[1]).toBe(stated?.[1]);
    const file = gzipSync(readFileSync(join(installed, "lib/standalone/quintic-loop.js")), { level: 9 }).length / 1000;
    expect(Math.abs(Number(stated![1]) - file) / file).toBeLessThan(0.03);
    expect(viteWidgetGzip).toBeGreaterThan(0);
    expect(Math.abs(Number(vite![1]) - viteWidgetGzip / 1000) / (viteWidgetGzip / 1000)).toBeLessThan(0.1);
  });

  it("names only files the package ships when it points at them", () => {
    const text = readme(ROOT);
    for (const path of ["docs/format.md", "lib/standalone/quintic-loop.js"]) {
      expect(text).toContain(path);
      expect(existsSync(join(installed, path)), path).toBe(true);
    }
    expect(text).not.toMatch(/shared\/SPEC\.md|shared\/seed/);
  });
});

describe("the format's own documentation", () => {
  it("is shipped as docs/format.md, with every part of the contract", () => {
    const doc = readFileSync(join(installed, "docs/format.md"), "utf8");
    const parts = ["## Parameters", "## Share links", "## Random draws", "## Segments", "### Accuracy"];
    parts.push(
      "the `via` key",
      "### Trajectory table",
      "### Coefficient table",
      "## Retiming (extension)",
      "## Tracks (extension)",
    );
    for (const heading of parts) expect(doc).toContain(heading);
    // Its facts are the package's own: the ranges it states are LIMITS'.
    expect(doc).toContain("1 … 10 000");
    expect(doc).toContain("0.001 … 10 000");
  });

  it("is what the declarations cite: none names a file the package does not ship", () => {
    const types = join(installed, "lib/types");
    const elsewhere: string[] = [];
    let citing = 0;
    for (const file of filesUnder(types)) {
      const text = readFileSync(join(types, file), "utf8");
      if (/\bSPEC(?:\.md|'s|:)|shared\/|seed's design|curve-generation/.test(text)) elsewhere.push(file);
      if (text.includes("docs/format.md")) citing++;
    }
    expect(elsewhere).toEqual([]);
    expect(citing).toBeGreaterThan(10);
  });
});
