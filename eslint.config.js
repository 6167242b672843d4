import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";
import { LAYERS, LAYER_PACKAGES } from "./layers.config.js";

/**
 * Imports point inward (layers.config.js): a layer imports only the layers it uses and no GUI
 * library unless it is the app; inside a layer, a room imports only the rooms before it, never
 * the ones after it nor the layer's root (its facade or composition root).
 */
function importRules() {
  const layers = Object.keys(LAYERS);
  const guiFree = Object.keys(LAYERS).filter((l) => !(LAYER_PACKAGES[l] ?? []).includes("lil-gui"));
  const blocks = [];
  for (const [layer, { uses, rooms }] of Object.entries(LAYERS)) {
    const outer = layers.filter((l) => l !== layer && !uses.includes(l)).map((l) => `**/${l}/**`);
    if (guiFree.includes(layer)) outer.push("lil-gui");
    const what = uses.length > 0 ? `only ${uses.join(", ")} of ours` : "nothing of ours";
    const gui = guiFree.includes(layer) ? " and no GUI library" : "";
    const layerRule = { group: outer, message: `${layer} imports ${what}${gui} (layers.config.js)` };
    const rule = (extra) => ["error", { patterns: [layerRule, ...extra] }];
    blocks.push({ files: [`src/${layer}/*.ts`], rules: { "no-restricted-imports": rule([]) } });
    rooms.forEach((room, i) => {
      const later = rooms.slice(i + 1);
      const extra = [
        { regex: "^\\.\\./[^/]+\\.ts$", message: `a room of ${layer} does not import the layer's root files` },
      ];
      if (later.length > 0) {
        extra.push({
          regex: `^\\.\\./(${later.join("|")})/`,
          message: `${layer}/${room} comes before ${later.join(", ")} (layers.config.js): it may not import them`,
        });
      }
      blocks.push({ files: [`src/${layer}/${room}/**/*.ts`], rules: { "no-restricted-imports": rule(extra) } });
    });
    if (rooms.length === 0)
      blocks.push({ files: [`src/${layer}/**/*.ts`], rules: { "no-restricted-imports": rule([]) } });
  }
  return blocks;
}

export default tseslint.config(
  { ignores: ["dist/", "lib/", "node_modules/", "coverage/", "python/"] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_" }],
    },
  },
  {
    // The core runs in Node and browsers alike: no DOM (its imports: importRules below).
    files: ["src/core/**/*.ts"],
    languageOptions: { globals: {} },
    rules: {
      "no-restricted-globals": ["error", "window", "document", "navigator", "location", "localStorage"],
      // Output must be identical in every engine: only + − × ÷ √ are correctly rounded everywhere.
      "no-restricted-properties": [
        "error",
        ...[
          "hypot",
          "pow",
          "exp",
          "expm1",
          "log",
          "log1p",
          "log2",
          "log10",
          "sin",
          "cos",
          "tan",
          "asin",
          "acos",
          "atan",
          "atan2",
          "sinh",
          "cosh",
          "tanh",
          "cbrt",
        ].map((property) => ({
          object: "Math",
          property,
          message: "engine-dependent rounding; the core's output must be bit-identical everywhere",
        })),
      ],
      "no-restricted-syntax": [
        "error",
        { selector: "BinaryExpression[operator='**']", message: "engine-dependent rounding (Math.pow)" },
      ],
    },
  },
  ...importRules(),
);
