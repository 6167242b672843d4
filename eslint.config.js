import js from "@eslint/js";
import tseslint from "typescript-eslint";
import globals from "globals";

export default tseslint.config(
  { ignores: ["dist/", "lib/", "node_modules/", "coverage/"] },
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
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            "**/render/**",
            "**/app/**",
            "**/widget/**",
            "**/embed/**",
            "**/gallery/**",
            "**/ui/**",
            "lil-gui",
          ],
        },
      ],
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
  {
    files: ["src/render/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        { patterns: ["**/app/**", "**/widget/**", "**/embed/**", "**/gallery/**", "**/ui/**", "lil-gui"] },
      ],
    },
  },
  {
    files: ["src/app/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: ["**/widget/**", "**/embed/**", "**/gallery/**"] }] },
  },
  {
    files: ["src/widget/**/*.ts", "src/embed/**/*.ts"],
    rules: { "no-restricted-imports": ["error", { patterns: ["**/app/**", "**/gallery/**", "lil-gui"] }] },
  },
  {
    files: ["src/gallery/**/*.ts"],
    rules: {
      "no-restricted-imports": ["error", { patterns: ["**/app/**", "**/widget/**", "**/embed/**", "lil-gui"] }],
    },
  },
  {
    // Plain page pieces (the notice) shared by the app and the gallery: the DOM and nothing of ours.
    files: ["src/ui/**/*.ts"],
    rules: {
      "no-restricted-imports": [
        "error",
        { patterns: ["**/core/**", "**/render/**", "**/app/**", "**/widget/**", "**/embed/**", "**/gallery/**"] },
      ],
    },
  },
);
