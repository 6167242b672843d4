import { resolve } from "node:path";
import { defineConfig } from "vite";

// Relative base: the same dist/ works from a domain root or any sub-path.
export default defineConfig({
  base: "./",
  resolve: {
    // lil-gui's package exports its module only; its stylesheet is bundled rather than injected
    // so that the app runs under a strict Content-Security-Policy.
    alias: { "lil-gui/style.css": resolve(import.meta.dirname, "node_modules/lil-gui/dist/lil-gui.css") },
  },
  // The generator worker (src/app/worker/) as a module of its own, loaded from the site's own
  // origin next to the page's scripts: no blob: or data: URL, so a strict CSP needs nothing new.
  worker: { format: "es" },
  build: {
    target: "es2022",
    rollupOptions: {
      input: {
        app: resolve(import.meta.dirname, "index.html"),
        embed: resolve(import.meta.dirname, "embed.html"),
      },
    },
  },
});
