import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: "unit",
          include: ["tests/**/*.test.ts"],
          exclude: ["tests/browser/**", "tests/engines/**"],
          environment: "node",
          testTimeout: 60_000,
        },
      },
      {
        // The production build in the system Chromium: globalSetup builds dist/ and serves it.
        test: {
          name: "browser",
          include: ["tests/browser/**/*.test.ts"],
          environment: "node",
          globalSetup: ["tests/browser/support/globalSetup.ts"],
          testTimeout: 60_000,
          hookTimeout: 120_000,
        },
      },
      {
        // The same JSON in Chromium, Firefox and WebKit as in Node: globalSetup builds the site into
        // a temporary folder and serves it; one file, the engines one after another.
        test: {
          name: "engines",
          include: ["tests/engines/**/*.test.ts"],
          environment: "node",
          globalSetup: ["tests/engines/support/globalSetup.ts"],
          testTimeout: 120_000,
          hookTimeout: 120_000,
        },
      },
    ],
  },
});
