// Sharing: the link and the embed snippets, to the clipboard where the browser allows it, else
// spelled out in a message the user can copy from.

import { embedSnippets, toQuery } from "../core/index.ts";
import type { LoopDocument } from "./store/index.ts";
import { shareUrl } from "./url.ts";

function copy(text: string, done: string, fallback: string, say: (text: string) => void): void {
  const spell = () => say(`${fallback} ${text}`);
  if (!navigator.clipboard) return spell();
  navigator.clipboard.writeText(text).then(() => say(done), spell);
}

export function copyLink(doc: LoopDocument, say: (text: string) => void): void {
  copy(shareUrl(doc.params, doc.seed), "Link copied", "Copy this link:", say);
}

/** Both ways to embed the loop: the widget's script tag and an iframe. */
export function copyEmbed(doc: LoopDocument, say: (text: string) => void): void {
  const { script, iframe } = embedSnippets(toQuery(doc.params, doc.seed), location.href);
  copy(`${script}\n\n${iframe}\n`, "Embed snippets copied: a script tag and an iframe", "Copy these snippets:", say);
}
