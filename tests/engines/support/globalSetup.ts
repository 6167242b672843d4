// Builds the app and the widget (as the browser tests do) into a temporary folder of its own, so
// that this suite and tests/browser never race on dist/, adds the widget's host page, and serves
// it on a free local port.

import { mkdtemp, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { build } from "vite";
import type { TestProject } from "vitest/node";
import { ROOT, serve } from "../../browser/support/server.ts";

declare module "vitest" {
  export interface ProvidedContext {
    enginesURL: string;
  }
}

/** The page that hosts `<quintic-loop>` elements, at the site's root next to widget/. */
export const WIDGET_PAGE = "__engines-widget.html";

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const dir = await mkdtemp(join(tmpdir(), "quintic-engines-"));
  await build({
    root: ROOT,
    configFile: join(ROOT, "vite.config.ts"),
    logLevel: "warn",
    build: { outDir: dir, emptyOutDir: true },
  });
  await build({
    root: ROOT,
    configFile: join(ROOT, "vite.widget.config.ts"),
    logLevel: "warn",
    build: { outDir: join(dir, "widget") },
  });
  await writeFile(
    join(dir, WIDGET_PAGE),
    `<!doctype html><html><head><meta charset="utf-8"><title>engines</title>
<script type="module" src="./widget/quintic-loop.js"></script>
<style>body { margin: 0 } quintic-loop { width: 300px; height: 200px; display: inline-block }</style>
</head><body></body></html>`,
  );
  const served = await serve(dir);
  project.provide("enginesURL", served.url);
  return async () => {
    await served.close();
    await rm(dir, { recursive: true, force: true });
  };
}
