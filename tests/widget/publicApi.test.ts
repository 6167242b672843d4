// Issue 24, item 8: the widget's types as a strict TypeScript user meets them. `quintic-loops/widget`
// exports the element, its tag and its types, each documented like the core's; the element's every
// property is typed (morph, via as text or an array, …), and the tag and the contour-change event are
// in the DOM's maps, so `addEventListener("contour-change", (e) => e.detail.json)` type-checks.

import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import ts from "typescript";
import { afterAll, beforeAll, describe, expect, it } from "vitest";

const index = fileURLToPath(new URL("../../src/widget/index.ts", import.meta.url));
const OPTIONS: ts.CompilerOptions = {
  target: ts.ScriptTarget.ES2022,
  module: ts.ModuleKind.ESNext,
  moduleResolution: ts.ModuleResolutionKind.Bundler,
  lib: ["lib.es2022.d.ts", "lib.dom.d.ts", "lib.dom.iterable.d.ts"],
  allowImportingTsExtensions: true,
  noEmit: true,
  strict: true,
  skipLibCheck: true,
  types: [],
};

let checker: ts.TypeChecker;
let exported: Map<string, ts.Symbol>;
let dir = "";

beforeAll(() => {
  const program = ts.createProgram([index], OPTIONS);
  checker = program.getTypeChecker();
  const module = checker.getSymbolAtLocation(program.getSourceFile(index)!)!;
  exported = new Map(
    checker
      .getExportsOfModule(module)
      .map((s) => [s.name, s.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(s) : s]),
  );
  dir = mkdtempSync(join(tmpdir(), "quintic-widget-types-"));
}, 60_000);

afterAll(() => {
  if (dir !== "") rmSync(dir, { recursive: true, force: true });
});

const documented = (s: ts.Symbol) =>
  ts.displayPartsToString(s.getDocumentationComment(checker)).trim() !== "" || s.getJsDocTags(checker).length > 0;

const GIFENC = fileURLToPath(new URL("../../src/render/record/gifenc.d.ts", import.meta.url));

/** The diagnostics of consumer files, strict, against src/widget/index.ts: one program for all. */
function check(sources: Record<string, string>): Record<string, string[]> {
  const files = Object.entries(sources).map(([name, source]) => {
    const file = join(dir, `${name}.ts`);
    writeFileSync(file, source.replaceAll("@WIDGET@", JSON.stringify(index)));
    return file;
  });
  const program = ts.createProgram([...files, GIFENC], OPTIONS);
  const all = ts.getPreEmitDiagnostics(program);
  return Object.fromEntries(
    Object.keys(sources).map((name, i) => [
      name,
      all.filter((d) => d.file?.fileName === files[i]).map((d) => ts.flattenDiagnosticMessageText(d.messageText, "\n")),
    ]),
  );
}

describe("quintic-loops/widget's types", () => {
  it("exports the element, its tag and its types, each documented", () => {
    const isValue = (s: ts.Symbol) => (s.flags & ts.SymbolFlags.Value) !== 0;
    const names = [...exported.keys()];
    expect(names.filter((n) => isValue(exported.get(n)!)).sort()).toEqual(["QuinticLoopElement", "TAG"]);
    expect(names.filter((n) => !isValue(exported.get(n)!)).sort()).toEqual([
      "ColourBy",
      "ContourChangeDetail",
      "DrawMode",
      "Pacing",
      "ReflectedProperties",
      "ThemeChoice",
    ]);
    expect(names.filter((n) => !documented(exported.get(n)!))).toEqual([]);
  });

  it("documents every member of the element that is its own (not HTMLElement's)", () => {
    const element = checker.getDeclaredTypeOfSymbol(exported.get("QuinticLoopElement")!);
    const own = checker
      .getPropertiesOfType(element)
      .filter((p) => (p.declarations ?? []).some((d) => d.getSourceFile().fileName.includes("/src/widget/")));
    const names = own.map((p) => p.name);
    for (const name of ["seed", "n", "T", "via", "morph", "colourBy", "colorBy", "playing", "appUrl", "appLink"]) {
      expect(names).toContain(name);
    }
    for (const name of ["play", "pause", "togglePlay", "newSeed", "setSpeed", "query", "frameCount"]) {
      expect(names).toContain(name);
    }
    const isPrivate = (p: ts.Symbol) =>
      (p.declarations ?? []).some((d) => (ts.getCombinedModifierFlags(d) & ts.ModifierFlags.Private) !== 0);
    expect(own.filter((p) => !isPrivate(p) && !documented(p)).map((p) => p.name)).toEqual([]);
  });

  it("types the tag, the event and every property, and refuses what the element does not take", () => {
    const { good, bad } = check({
      good: `
import { QuinticLoopElement, TAG, type ContourChangeDetail } from @WIDGET@;
const el = document.createElement("quintic-loop");
const same: QuinticLoopElement | null = document.querySelector(TAG);
el.addEventListener("contour-change", (e) => {
  const detail: ContourChangeDetail = e.detail;
  const text: string = e.detail.json + e.detail.query;
  void detail; void text;
});
el.n = 7;
el.n = "7";
const n: number = el.n;
el.T = 2.5;
el.via = [{ x: 0, y: 0, vx: 1, vy: 0, ax: 0, ay: 0 }];
el.via = "0,0,1,0,0,0";
el.via = null;
const via: string | null = el.via;
el.morph = "8s";
el.morph = 8;
el.morph = false;
const morph: string = el.morph;
el.mode = "pen";
el.colorBy = "speed";
el.autoplay = "off";
const playing: boolean = el.playing;
el.appUrl = "https://example.org/loops/";
const link: string | null = el.appLink;
export { same, n, via, morph, playing, link };
`,
      bad: `
import type {} from @WIDGET@;
const el = document.createElement("quintic-loop");
el.mode = "brush";
el.via = 5;
const n: string = el.n;
el.addEventListener("contour-change", (e) => e.detail.nope);
export { n };
`,
    });
    expect(good).toEqual([]);
    const text = bad.join("\n");
    expect(text).toMatch(/Type '"brush"' is not assignable to type 'DrawMode \| null'/);
    expect(text).toMatch(/Type '5' is not assignable to type 'string \| readonly ViaPoint\[\] \| null'/);
    expect(text).toMatch(/Type 'number' is not assignable to type 'string'/);
    expect(text).toMatch(/Property 'nope' does not exist on type 'ContourChangeDetail'/);
  });
});
