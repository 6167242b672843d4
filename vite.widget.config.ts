import { resolve } from "node:path";
import { defineConfig } from "vite";

// The <quintic-loop> module as one self-contained ES file, dist/widget/quintic-loop.js, built
// after the app (`npm run build`) into the same dist/ without clearing it.
export default defineConfig({
  base: "./",
  publicDir: false,
  resolve: {
    // seedrandom's index adds five other generators the core never calls (it uses the default,
    // ARC4, which is this file's export): about 1.5 KB gzipped of the size budget.
    alias: [
      { find: /^seedrandom$/, replacement: resolve(import.meta.dirname, "node_modules/seedrandom/seedrandom.js") },
    ],
  },
  build: {
    target: "es2022",
    outDir: "dist/widget",
    emptyOutDir: false,
    minify: true,
    // Library mode leaves whitespace in ES output by default (for downstream bundlers); this
    // file is loaded as is, so minify it fully.
    rolldownOptions: { output: { minify: true } },
    lib: {
      entry: resolve(import.meta.dirname, "src/widget/index.ts"),
      formats: ["es"],
      fileName: () => "quintic-loop.js",
    },
  },
});
