import { mkdirSync, writeFileSync } from "node:fs";
import { dirname, relative, resolve } from "node:path";
import ts from "typescript";
import { build, defineConfig, type Plugin } from "vite";
import { widgetBuild } from "./vite.widget.config.ts";

// The npm package's build (`npm run build:lib`), into lib/ (not dist/, which is the site):
// - lib/index.js: the core (quintic-loops), ESM, for Node ≥ 20 and browsers, no DOM, over one
//   file a module in lib/core/ (and lib/render/, lib/widget/, lib/cli/ for the others);
// - lib/widget.js: `quintic-loops/widget`, importing it defines <quintic-loop>;
// - lib/standalone/quintic-loop.js: the same element as one minified file (its recorder beside
//   it), for a <script type="module"> from a CDN, as the site's dist/widget/ has it;
// - lib/cli.js and lib/cli-worker.js: the `quintic-loops` command and its worker threads;
// - lib/types/: the declarations (tsc), from src/core/index.ts and src/widget/index.ts.
// Nothing is left to resolve: no bare import but node:'s (the CLI's), so a browser loads
// lib/index.js and lib/widget.js as they are, and the package has no dependencies. The "Open in
// app" link shows only with app-url (no app is deployed beside an installed package).
// QUINTIC_LIB_QUICK=1 skips the declarations and the standalone file (the CLI tests build into
// a folder of their own that way, in about a second).

const root = import.meta.dirname;
const outDir = resolve(root, "lib");
const quick = process.env.QUINTIC_LIB_QUICK === "1";

/** lib/standalone/: the widget as the site builds it, but with no app beside it. */
function standaloneWidget(): Plugin {
  let out = outDir;
  let logLevel: "info" | "warn" | "error" | "silent" | undefined;
  return {
    name: "quintic-loops-standalone-widget",
    apply: "build",
    configResolved(config) {
      out = resolve(config.root, config.build.outDir);
      logLevel = config.logLevel;
    },
    async closeBundle() {
      if (quick) return;
      const config = widgetBuild({ outDir: resolve(out, "standalone"), appBesideModule: false });
      await build({ ...config, configFile: false, root, logLevel });
    },
  };
}

/** Declarations of what the package's entries reach, with ".ts" specifiers written ".js". */
function declarations(): Plugin {
  let out = outDir;
  return {
    name: "quintic-loops-declarations",
    apply: "build",
    configResolved(config) {
      out = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      if (quick) return;
      const options: ts.CompilerOptions = {
        target: ts.ScriptTarget.ES2022,
        module: ts.ModuleKind.ESNext,
        moduleResolution: ts.ModuleResolutionKind.Bundler,
        lib: ["lib.es2022.d.ts", "lib.dom.d.ts", "lib.dom.iterable.d.ts"],
        strict: true,
        allowImportingTsExtensions: true,
        verbatimModuleSyntax: true,
        declaration: true,
        emitDeclarationOnly: true,
        stripInternal: true,
        skipLibCheck: true,
        types: [],
        rootDir: resolve(root, "src"),
        declarationDir: resolve(out, "types"),
      };
      // gifenc ships no types: the widget's recorder (loaded with import()) reaches it.
      const entries = ["src/core/index.ts", "src/widget/index.ts", "src/render/record/gifenc.d.ts"].map((file) =>
        resolve(root, file),
      );
      const program = ts.createProgram(entries, options);
      const result = program.emit(undefined, (file, text) => {
        mkdirSync(dirname(file), { recursive: true });
        writeFileSync(file, text.replace(/(from\s+|import\()(["'])(\.{1,2}\/[^"']+)\.ts\2/g, "$1$2$3.js$2"));
      });
      const errors = [...ts.getPreEmitDiagnostics(program), ...result.diagnostics].filter(
        (d) => d.category === ts.DiagnosticCategory.Error,
      );
      for (const d of errors) {
        const where = d.file ? `${relative(root, d.file.fileName)}: ` : "";
        this.warn(`${where}${ts.flattenDiagnosticMessageText(d.messageText, "\n")}`);
      }
      if (result.emitSkipped) this.error("declarations were not written");
    },
  };
}

export default defineConfig({
  publicDir: false,
  plugins: [declarations(), standaloneWidget()],
  define: { __QUINTIC_APP_BESIDE_MODULE__: "false" },
  build: {
    target: "es2022",
    outDir,
    emptyOutDir: true,
    minify: false,
    sourcemap: false,
    copyPublicDir: false,
    lib: {
      entry: {
        index: resolve(root, "src/core/index.ts"),
        widget: resolve(root, "src/widget/index.ts"),
        cli: resolve(root, "src/cli/main.ts"),
        "cli-worker": resolve(root, "src/cli/worker.ts"),
      },
      formats: ["es"],
      // One file a source module (below): src/core/params/params.ts is lib/core/params/params.js;
      // bundled packages (the recorder's encoders) go to lib/vendor/, since npm leaves out any
      // folder named node_modules.
      fileName: (_format, name) => `${name.replace(/^(?:.*\/)?node_modules\//, "vendor/")}.js`,
    },
    rolldownOptions: {
      external: [/^node:/],
      // Modules kept apart, with "sideEffects" in package.json naming the few files that have
      // any: a consumer's bundler then drops every module it does not use, so that importing one
      // constant brings one module, not the generator, the tables and every table's buffers.
      output: { preserveModules: true, preserveModulesRoot: resolve(root, "src") },
    },
  },
});
