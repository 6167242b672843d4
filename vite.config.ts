import { resolve } from "node:path";
import { defineConfig } from "vite";

// Relative base: the same dist/ works from a domain root or any sub-path.
export default defineConfig({
  base: "./",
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
