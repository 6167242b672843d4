// The tree against layers.config.js: every folder of src/ is a listed layer or room with a header
// (README.md), imports go only inward and to earlier rooms, no two files reach each other through
// imports (no circles), and no file or folder outgrows the size where it asks to be split.

import { existsSync, readdirSync, readFileSync, statSync } from "node:fs";
import { dirname, join, normalize, relative } from "node:path";
import { describe, expect, it } from "vitest";
import { LAYERS } from "../layers.config.js";

const ROOT = join(import.meta.dirname, "..");
const SRC = join(ROOT, "src");
const IMPORT =
  /(?:import|export)\s[^'";]*?from\s*["']([^"']+)["']|import\s*\(\s*["']([^"']+)["']\s*\)|import\s+["']([^"']+)["']/g;

function sourceFiles(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) sourceFiles(path, out);
    else if (name.endsWith(".ts")) out.push(path);
  }
  return out;
}

const files = sourceFiles(SRC);
/** Each file's relative imports, resolved to files of src/. */
const graph = new Map<string, string[]>(
  files.map((file) => {
    const deps: string[] = [];
    for (const m of readFileSync(file, "utf8").matchAll(IMPORT)) {
      const spec = m[1] ?? m[2] ?? m[3];
      if (spec.startsWith(".") && spec.endsWith(".ts")) deps.push(normalize(join(dirname(file), spec)));
    }
    return [file, deps];
  }),
);
const rel = (file: string) => relative(SRC, file);

/** Layer and room of a file: src/<layer>/<room>/file.ts, or room "" for a layer's root files. */
function place(file: string): { layer: string; room: string } {
  const parts = rel(file).split("/");
  return { layer: parts[0], room: parts.length > 2 ? parts[1] : "" };
}

describe("architecture", () => {
  it("has no import circles", () => {
    // Tarjan's strongly connected components: any component of two or more files is a circle.
    const index = new Map<string, number>();
    const low = new Map<string, number>();
    const stack: string[] = [];
    const onStack = new Set<string>();
    const circles: string[][] = [];
    let next = 0;
    const visit = (v: string) => {
      index.set(v, next);
      low.set(v, next++);
      stack.push(v);
      onStack.add(v);
      for (const w of graph.get(v) ?? []) {
        if (!graph.has(w)) continue;
        if (!index.has(w)) {
          visit(w);
          low.set(v, Math.min(low.get(v)!, low.get(w)!));
        } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
      }
      if (low.get(v) === index.get(v)) {
        const component: string[] = [];
        let w: string;
        do {
          w = stack.pop()!;
          onStack.delete(w);
          component.push(rel(w));
        } while (w !== v);
        if (component.length > 1) circles.push(component);
      }
    };
    for (const file of graph.keys()) if (!index.has(file)) visit(file);
    expect(circles).toEqual([]);
  });

  it("imports only inward, and only from earlier rooms of the same layer", () => {
    const wrong: string[] = [];
    for (const [file, deps] of graph) {
      const from = place(file);
      const spec = LAYERS[from.layer];
      for (const dep of deps) {
        const to = place(dep);
        if (to.layer !== from.layer) {
          if (!spec.uses.includes(to.layer)) wrong.push(`${rel(file)} → ${rel(dep)} (layer)`);
          continue;
        }
        if (from.room === "" || from.room === to.room) continue;
        const rooms = spec.rooms;
        if (to.room === "" || rooms.indexOf(to.room) > rooms.indexOf(from.room)) {
          wrong.push(`${rel(file)} → ${rel(dep)} (room order)`);
        }
      }
    }
    expect(wrong).toEqual([]);
  });

  it("lists every layer and room, and each folder has a header saying what it is for", () => {
    const folders = readdirSync(SRC).filter((name) => statSync(join(SRC, name)).isDirectory());
    expect(folders.sort()).toEqual(Object.keys(LAYERS).sort());
    const missing: string[] = [];
    for (const [layer, { rooms }] of Object.entries(LAYERS)) {
      const dir = join(SRC, layer);
      const sub = readdirSync(dir).filter((name) => statSync(join(dir, name)).isDirectory() && name !== "fonts");
      expect(sub.sort(), layer).toEqual([...rooms].sort());
      for (const folder of [dir, ...rooms.map((room) => join(dir, room))]) {
        const header = join(folder, "README.md");
        if (!existsSync(header) || readFileSync(header, "utf8").trim().split(/\s+/).length < 20)
          missing.push(rel(folder));
      }
    }
    expect(missing).toEqual([]);
  });

  it("keeps files under 400 lines and folders under 15 modules", () => {
    const long = files
      .map((file) => [rel(file), readFileSync(file, "utf8").trimEnd().split("\n").length] as const)
      .filter(([, lines]) => lines > 400);
    expect(long).toEqual([]);
    const counts = new Map<string, number>();
    for (const file of files) counts.set(rel(dirname(file)), (counts.get(rel(dirname(file))) ?? 0) + 1);
    expect([...counts].filter(([, n]) => n > 15)).toEqual([]);
  });
});
