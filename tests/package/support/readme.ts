// The README's code blocks, for the tests that run them as a reader would.

import { readFileSync } from "node:fs";
import { join } from "node:path";

/** The README's text. */
export function readme(root: string): string {
  return readFileSync(join(root, "README.md"), "utf8");
}

/** The text of the section under the `## heading`, up to the next `## `. */
export function section(text: string, heading: string): string {
  const start = text.indexOf(`\n## ${heading}\n`);
  if (start === -1) throw new Error(`README has no section "## ${heading}"`);
  const end = text.indexOf("\n## ", start + 4);
  return text.slice(start, end === -1 ? undefined : end);
}

/** The fenced code blocks of one language in `text`, in order. */
export function codeBlocks(text: string, language: string): string[] {
  return [...text.matchAll(new RegExp(`^\`\`\`${language}\\n([\\s\\S]*?)^\`\`\`$`, "gm"))].map((m) => m[1]);
}
