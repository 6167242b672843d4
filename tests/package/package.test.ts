// The package as a consumer gets it: `npm pack` (which builds lib/), then, in a temporary
// project, an install from the tarball alone, offline, and every way in: a Node ESM script, a
// strict type-check, the CLI from node_modules/.bin and a Vite build importing the widget.

import { execFile } from "node:child_process";
import { createHash } from "node:crypto";
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { promisify } from "node:util";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { generate, toJSON, toQuery, toSVG } from "../../src/core/index.ts";
import { ROOT } from "../support/cli.ts";

const exec = promisify(execFile);
const pkg = JSON.parse(readFileSync(join(ROOT, "package.json"), "utf8")) as {
  name: string;
  version: string;
  dependencies: Record<string, string>;
};
const TARBALL = `${pkg.name}-${pkg.version}.tgz`;
let dir = "";
let app = "";
let packed: string[] = [];

const node = (args: string[], cwd = app) => exec(process.execPath, args, { cwd, timeout: 120_000 });
const npm = (args: string[], cwd: string) =>
  exec("npm", [...args, "--no-audit", "--no-fund", "--loglevel=error"], { cwd, timeout: 180_000 });

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), "quintic-package-"));
  // What prepack does for a real `npm pack`, done apart, so that the pack's stdout is its JSON
  // report alone: a build's log (coloured where the CI forces colour) has brackets of its own.
  await npm(["run", "build:lib"], ROOT);
  const { stdout } = await npm(["pack", "--json", "--ignore-scripts", "--pack-destination", dir], ROOT);
  const report = JSON.parse(stdout) as { files: { path: string }[] }[];
  packed = report[0].files.map((f) => f.path).sort();

  // The install is offline: the lock pins seedrandom as the repository's does, so npm takes it
  // from its cache by integrity (`npm ci` of this repository put it there) and fetches nothing.
  // (A bare `npm install --offline ./x.tgz` needs seedrandom's registry document, which npm's
  // cache does not always keep in a form it may use offline.)
  app = join(dir, "app");
  mkdirSync(app);
  const lock = JSON.parse(readFileSync(join(ROOT, "package-lock.json"), "utf8")) as {
    packages: Record<string, object>;
  };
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
        dependencies: pkg.dependencies,
        bin: { "quintic-loops": "lib/cli.js" },
      },
      ...Object.fromEntries(
        Object.keys(pkg.dependencies).map((name) => [`node_modules/${name}`, lock.packages[`node_modules/${name}`]]),
      ),
    },
  };
  writeFileSync(join(app, "package-lock.json"), JSON.stringify(consumerLock, null, 2));
  await npm(["ci", "--offline"], app);
}, 240_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

describe("the packed tarball", () => {
  it("ships lib/, the licence, the README and package.json, and nothing of src/ or the site", () => {
    expect(packed).toContain("LICENSE");
    expect(packed).toContain("README.md");
    expect(packed).toContain("package.json");
    for (const file of ["lib/index.js", "lib/widget.js", "lib/cli.js", "lib/cli-worker.js"])
      expect(packed).toContain(file);
    expect(packed).toContain("lib/types/core/index.d.ts");
    expect(packed).toContain("lib/types/widget/index.d.ts");
    const others = packed.filter((f) => !f.startsWith("lib/") && !["LICENSE", "README.md", "package.json"].includes(f));
    expect(others).toEqual([]);
    expect(packed.filter((f) => /\.ts$/.test(f) && !f.endsWith(".d.ts"))).toEqual([]);
  });

  it("installs only itself and seedrandom (no lil-gui)", () => {
    const installed = readdirSync(join(app, "node_modules")).filter((name) => !name.startsWith("."));
    expect(installed.sort()).toEqual([pkg.name, "seedrandom"]);
    expect(Object.keys(pkg.dependencies)).toEqual(["seedrandom"]);
  });
});

describe("a consumer", () => {
  it("imports the core in a Node ESM script, with the repository's output, and no deep imports", async () => {
    writeFileSync(
      join(app, "use.mjs"),
      `import { generate, toJSON, toSVG, toQuery, PARAM_SPECS } from "quintic-loops";
const g = generate({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42");
process.stdout.write(JSON.stringify({ json: toJSON(g), svg: toSVG(g.contour), query: toQuery(g.params, g.seed), keys: PARAM_SPECS.map((s) => s.key) }));
let blocked = false;
try { await import("quintic-loops/lib/index.js"); } catch (e) { blocked = e.code === "ERR_PACKAGE_PATH_NOT_EXPORTED"; }
if (!blocked) process.exitCode = 3;
`,
    );
    const { stdout } = await node(["use.mjs"]);
    const out = JSON.parse(stdout) as { json: string; svg: string; query: string; keys: string[] };
    const g = generate({ viaPointCount: 7, stepSize: 12.5 }, "misty-heron-42");
    expect(out.json).toBe(toJSON(g));
    expect(out.svg).toBe(toSVG(g.contour));
    expect(out.query).toBe(toQuery(g.params, g.seed));
    expect(out.keys).toEqual(["n", "r", "T", "x0", "x1", "y0", "y1", "v", "a"]);
  });

  it("type-checks a consumer file with tsc --noEmit --strict against the shipped declarations", async () => {
    writeFileSync(
      join(app, "consumer.ts"),
      `import { generate, toJSON, parseQuery, PARAM_SPECS, type ContourParams, type Generated } from "quintic-loops";
import { QuinticLoopElement, TAG, type ContourChangeDetail } from "quintic-loops/widget";
const params: Partial<ContourParams> = { viaPointCount: 7 };
const g: Generated = generate(params, "s");
export const text: string = toJSON(g);
export const n: number = g.contour.length + PARAM_SPECS.length + parseQuery("seed=a").params.viaPointCount;
export const element: QuinticLoopElement | null = document.querySelector(TAG);
export const listen = (e: CustomEvent<ContourChangeDetail>): string => e.detail.query;
// @ts-expect-error: generate wants a seed
generate({});
`,
    );
    const options = {
      strict: true,
      module: "nodenext",
      moduleResolution: "nodenext",
      target: "es2022",
      lib: ["es2022", "dom"],
      types: [],
      skipLibCheck: false,
    };
    writeFileSync(join(app, "tsconfig.json"), JSON.stringify({ compilerOptions: options, files: ["consumer.ts"] }));
    const tsc = join(ROOT, "node_modules/typescript/bin/tsc");
    await expect(node([tsc, "--noEmit", "--strict", "-p", "."])).resolves.toMatchObject({ stdout: "" });
  });

  it("runs the CLI from node_modules/.bin", async () => {
    const bin = join(app, "node_modules/.bin/quintic-loops");
    const opts = { cwd: app, timeout: 60_000 };
    const [version, one, batch] = await Promise.all([
      exec(bin, ["--version"], opts),
      exec(bin, ["generate", "--seed", "misty-heron-42", "--n", "7"], opts),
      exec(bin, ["batch", "-c", "40", "-p", "pkg", "-o", "-", "-j", "2", "-q"], opts),
    ]);
    expect(version.stdout).toBe(`${pkg.version}\n`);
    expect(one.stdout).toBe(toJSON(generate({ viaPointCount: 7 }, "misty-heron-42")));
    const lines = batch.stdout.trim().split("\n");
    expect(lines).toHaveLength(40);
    expect(lines[39]).toBe(JSON.stringify(JSON.parse(toJSON(generate({}, "pkg-39")))));
  });

  it("builds a minimal Vite project importing quintic-loops/widget", async () => {
    const site = join(app, "site");
    mkdirSync(site);
    writeFileSync(
      join(site, "index.html"),
      `<!doctype html>\n<html><body><quintic-loop seed="misty-heron-42" n="7"></quintic-loop>\n<script type="module" src="./main.js"></script></body></html>\n`,
    );
    writeFileSync(
      join(site, "main.js"),
      `import { TAG } from "quintic-loops/widget";\nimport { toQuery } from "quintic-loops";\nconsole.log(TAG, toQuery({ viaPointCount: 7 }, "s"));\n`,
    );
    await node([join(ROOT, "node_modules/vite/bin/vite.js"), "build", "--logLevel", "error"], site);
    const assets = readdirSync(join(site, "dist/assets")).filter((f) => f.endsWith(".js"));
    const html = readFileSync(join(site, "dist/index.html"), "utf8");
    expect(html).toContain("<quintic-loop");
    // One file loads with the page; the others are the Record button's recorder and encoders,
    // which that file reaches only through import(), on the first recording.
    const entry = assets.filter((f) => html.includes(f));
    expect(entry).toHaveLength(1);
    const bundle = readFileSync(join(site, "dist/assets", entry[0]), "utf8");
    expect(bundle).toContain("quintic-loop");
    expect(bundle).toContain("customElements");
    expect(bundle).not.toMatch(/(\bfrom|\bimport)\s*["'`]\.{1,2}\//);
  });
});
