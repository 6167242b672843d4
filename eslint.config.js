import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";

export default tseslint.config(
  { ignores: ["dist/", "node_modules/", "coverage/"] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_" }],
    },
  },
  {
    // The core runs in Node and browsers alike: no DOM, no imports from the outer layers.
    files: ["src/core/**/*.ts"],
    languageOptions: { globals: {} },
    rules: {
      "no-restricted-imports": ["error", { patterns: ["../render/*", "../app/*", "../widget/*", "lil-gui"] }],
      "no-restricted-globals": ["error", "window", "document", "navigator", "location", "localStorage"],
    },
  },
  {
    files: ["src/render/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: ["../app/*", "../widget/*", "lil-gui"] }] },
  },
);
