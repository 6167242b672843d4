import { resolve } from "node:path";
import { build, defineConfig, type Plugin, type UserConfig } from "vite";

const root = import.meta.dirname;
const RECORDER = resolve(root, "src/render/record/recorder.ts");
/** The recorder's own file, next to the widget's: what Record loads on its first click. */
const RECORDER_FILE = "quintic-loop-record.js";

const shared: UserConfig = {
  base: "./",
  publicDir: false,
  resolve: {
    // seedrandom's index adds five other generators the core never calls (it uses the default,
    // ARC4, which is this file's export): about 1.5 KB gzipped of the size budget.
    alias: [{ find: /^seedrandom$/, replacement: resolve(root, "node_modules/seedrandom/seedrandom.js") }],
  },
};

/**
 * The widget's Record button loads the recorder (src/render/record/) with import(). Split the
 * usual way, rolldown moves the modules both need (the painter, the core) into common chunks
 * that the widget would load at once, and the widget would no longer be one file. So the
 * recorder is built on its own, with its own copy of what it draws with, into
 * dist/widget/quintic-loop-record.js (its encoders in chunks beside it), and the widget's
 * import() points there.
 */
function recorderAsItsOwnFile(): Plugin {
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
        ...shared,
        configFile: false,
        root,
        logLevel,
        build: {
          target: "es2022",
          outDir,
          emptyOutDir: false,
          minify: true,
          rolldownOptions: { output: { minify: true, chunkFileNames: "quintic-loop-record-[name]-[hash].js" } },
          lib: { entry: RECORDER, formats: ["es"], fileName: () => RECORDER_FILE },
        },
      });
    },
  };
}

// The <quintic-loop> module as one self-contained ES file, dist/widget/quintic-loop.js, built
// after the app (`npm run build`) into the same dist/ without clearing it; the recorder beside it.
export default defineConfig({
  ...shared,
  plugins: [recorderAsItsOwnFile()],
  build: {
    target: "es2022",
    outDir: "dist/widget",
    emptyOutDir: false,
    minify: true,
    // Library mode leaves whitespace in ES output by default (for downstream bundlers); this
    // file is loaded as is, so minify it fully.
    rolldownOptions: { output: { minify: true } },
    lib: {
      entry: resolve(root, "src/widget/index.ts"),
      formats: ["es"],
      fileName: () => "quintic-loop.js",
    },
  },
});
