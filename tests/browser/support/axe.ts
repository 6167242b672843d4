// axe-core run inside a page: WCAG 2.0/2.1/2.2 A and AA rules, violations as short lines; plus
// the product's own rule that no text shown is under 12 px (shadow roots included), which axe
// does not check.

import { createRequire } from "node:module";
import { readFileSync } from "node:fs";
import type { Page } from "playwright-core";

const source = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");
const TAGS = ["wcag2a", "wcag2aa", "wcag21aa", "wcag22aa"];

/** "rule: target (summary)" for each failing node; [] when the page passes. */
export async function axeViolations(page: Page): Promise<string[]> {
  // Evaluated over the DevTools protocol, so the page's strict CSP does not stand in the way.
  if (!(await page.evaluate(() => "axe" in window))) await page.evaluate(source);
  return page.evaluate(async (tags) => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<AxeResult> } }).axe;
    interface AxeResult {
      violations: { id: string; nodes: { target: string[]; failureSummary?: string }[] }[];
    }
    const result = await axe.run(document, { runOnly: { type: "tag", values: tags } });
    const small: string[] = [];
    const visit = (root: Document | ShadowRoot) => {
      for (const el of root.querySelectorAll("*")) {
        if (el.shadowRoot) visit(el.shadowRoot);
        const text = [...el.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim() !== "");
        if (!text || el.getClientRects().length === 0) continue;
        const style = getComputedStyle(el);
        if (style.visibility === "hidden" || style.clipPath === "inset(50%)") continue;
        const size = parseFloat(style.fontSize);
        if (size < 12) small.push(`text-under-12px: ${el.tagName.toLowerCase()}.${el.className} (${size} px)`);
      }
    };
    visit(document);
    return [
      ...result.violations.flatMap((v) =>
        v.nodes.map((n) => `${v.id}: ${n.target.join(" ")} (${(n.failureSummary ?? "").split("\n")[1]?.trim() ?? ""})`),
      ),
      ...small,
    ];
  }, TAGS);
}
