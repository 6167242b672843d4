import { resolve } from "node:path";
import { build, defineConfig, type Plugin, type UserConfig } from "vite";

const root = import.meta.dirname;
const RECORDER = resolve(root, "src/render/record/recorder.ts");
/** The recorder's own file, next to the widget's: what Record loads on its first click. */
const RECORDER_FILE = "quintic-loop-record.js";

/** Where the widget file is built, and whether an app is deployed beside it (src/widget/appLink.ts). */
export interface WidgetBuild {
  outDir: string;
  /** The site (dist/widget/): true; the npm package's standalone copy (lib/standalone/): false. */
  appBesideModule: boolean;
}

// The core's generator is its own ESM module (src/core/params/arc4.ts): nothing to alias.
const shared = (appBesideModule: boolean): UserConfig => ({
  base: "./",
  publicDir: false,
  define: { __QUINTIC_APP_BESIDE_MODULE__: JSON.stringify(appBesideModule) },
});

/**
 * The widget's Record button loads the recorder (src/render/record/) with import(). Split the
 * usual way, rolldown moves the modules both need (the painter, the core) into common chunks
 * that the widget would load at once, and the widget would no longer be one file. So the
 * recorder is built on its own, with its own copy of what it draws with, into
 * dist/widget/quintic-loop-record.js (its encoders in chunks beside it), and the widget's
 * import() points there.
 */
function recorderAsItsOwnFile(appBesideModule: boolean): Plugin {
  let outDir = "";
  let logLevel: UserConfig["logLevel"];
  return {
    name: "widget-recorder-file",
    enforce: "pre",
    apply: "build",
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
      logLevel = config.logLevel;
    },
    async resolveId(source, importer, options) {
      if (importer === undefined || !source.includes("record/recorder")) return null;
      const resolved = await this.resolve(source, importer, { ...options, skipSelf: true });
      return resolved?.id === RECORDER ? { id: `./${RECORDER_FILE}`, external: true } : null;
    },
    async closeBundle() {
      await build({
        ...shared(appBesideModule),
        configFile: false,
        root,
        logLevel,
        build: {
          target: "es2022",
          outDir,
          emptyOutDir: false,
          minify: true,
          rolldownOptions: {
            output: { minify: true, chunkFileNames: "quintic-loop-record-[name]-[hash].js" },
          },
          lib: { entry: RECORDER, formats: ["es"], fileName: () => RECORDER_FILE },
        },
      });
    },
  };
}

/**
 * The <quintic-loop> module as one minified ES file, `quintic-loop.js`, that draws a loop on its
 * own, with the chunks of its features (quintic-loop-<name>-<hash>.js) and the recorder beside it: for the site (the default export below) and, with no app beside it, for the
 * npm package's lib/standalone/ (vite.lib.config.ts), which a page may load from a CDN as it is.
 */
export function widgetBuild({ outDir, appBesideModule }: WidgetBuild): UserConfig {
  return {
    ...shared(appBesideModule),
    plugins: [recorderAsItsOwnFile(appBesideModule)],
    build: {
      target: "es2022",
      outDir,
      emptyOutDir: false,
      minify: true,
      // Library mode leaves whitespace in ES output by default (for downstream bundlers); this
      // file is loaded as is, so minify it fully. What a feature needs only once it is used
      // (src/widget/lazy.ts: morph, colour-by's legend, the control bar and Record, the track,
      // retiming) is loaded with import() from chunks beside it, quintic-loop-<name>-<hash>.js.
      // "allow-extension": what the entry and a chunk share stays in the entry, which the chunk
      // imports back (library mode's "strict" would move it into a common chunk that the entry
      // loads at once, so the first file would be two).
      rolldownOptions: {
        preserveEntrySignatures: "allow-extension",
        output: { minify: true, chunkFileNames: "quintic-loop-[name]-[hash].js" },
      },
      lib: {
        entry: resolve(root, "src/widget/index.ts"),
        formats: ["es"],
        fileName: () => "quintic-loop.js",
      },
    },
  };
}

// The site's copy, dist/widget/quintic-loop.js, built after the app (`npm run build`) into the
// same dist/ without clearing it: its "Open in app" link goes to the app beside it.
export default defineConfig(widgetBuild({ outDir: "dist/widget", appBesideModule: true }));
