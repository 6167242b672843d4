import { resolve } from "node:path";
import { defineConfig, type Plugin } from "vite";

/**
 * lil-gui's stylesheet carries its icon font (folder arrows, check marks) as a data: URL, which a
 * strict Content-Security-Policy (`default-src 'self'`, no `font-src data:`) refuses, leaving the
 * panel without its icons and an error in the console. The same bytes ship as a file instead.
 */
function lilGuiFontAsFile(): Plugin {
  return {
    name: "lil-gui-font-as-file",
    enforce: "pre",
    transform(code, id) {
      if (!id.endsWith("lil-gui/dist/lil-gui.css")) return null;
      const font = /url\("data:application\/font-woff2;[^"]*"\)/;
      if (!font.test(code)) throw new Error("lil-gui's stylesheet no longer has its data: font; update vite.config.ts");
      return code.replace(font, 'url("/src/app/fonts/lil-gui-icons.woff2")');
    },
  };
}

// Relative base: the same dist/ works from a domain root or any sub-path.
export default defineConfig({
  base: "./",
  plugins: [lilGuiFontAsFile()],
  // The site deploys the app beside its widget module: "Open in app" may point there
  // (src/widget/appLink.ts; the npm package's builds leave this unset).
  define: { __QUINTIC_APP_BESIDE_MODULE__: "true" },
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
    // Fonts as files: a strict CSP's default-src 'self' refuses data: fonts.
    assetsInlineLimit: (file) => (file.endsWith(".woff2") ? false : undefined),
    rollupOptions: {
      input: {
        app: resolve(import.meta.dirname, "index.html"),
        embed: resolve(import.meta.dirname, "embed.html"),
        gallery: resolve(import.meta.dirname, "gallery.html"),
      },
    },
  },
});
