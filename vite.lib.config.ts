import { mkdirSync, writeFileSync } from "node:fs";
import { dirname, relative, resolve } from "node:path";
import ts from "typescript";
import { defineConfig, type Plugin } from "vite";

// The npm package's build (`npm run build:lib`), into lib/ (not dist/, which is the site):
// - lib/index.js: the core (quintic-loops), ESM, for Node ≥ 20 and browsers, no DOM;
// - lib/widget.js: `quintic-loops/widget`, importing it defines <quintic-loop>;
// - lib/cli.js and lib/cli-worker.js: the `quintic-loops` command and its worker threads;
// - lib/types/: the declarations (tsc), from src/core/index.ts and src/widget/index.ts.
// seedrandom stays an import: it is the package's one dependency. QUINTIC_LIB_NO_TYPES=1 skips
// the declarations (the CLI tests build into a folder of their own that way, in about a second).

const root = import.meta.dirname;
const outDir = resolve(root, "lib");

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
      if (process.env.QUINTIC_LIB_NO_TYPES === "1") return;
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
  plugins: [declarations()],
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
      fileName: (_format, name) => `${name}.js`,
    },
    rolldownOptions: {
      external: [/^node:/, "seedrandom"],
      output: { chunkFileNames: "[name]-[hash].js" },
    },
  },
});
