// Sharing: the link and the embed snippets, to the clipboard where the browser allows it, else
// spelled out in a message the user can copy from.

import { embedSnippets } from "../../core/index.ts";
import type { LoopDocument } from "../store/index.ts";
import { MAX_LINK_VIA_POINTS, isLinkable, queryOf, shareUrl } from "./url.ts";

function copy(text: string, done: string, fallback: string, say: (text: string) => void): void {
  const spell = () => say(`${fallback} ${text}`);
  if (!navigator.clipboard) return spell();
  navigator.clipboard.writeText(text).then(() => say(done), spell);
}

/** Why this document cannot be shared as a link, or null when it can. */
export function unlinkableReason(doc: LoopDocument): string | null {
  if (isLinkable(doc)) return null;
  return `This edited loop has ${doc.viaPoints?.length} via points; a link holds at most ${MAX_LINK_VIA_POINTS}. Use Export JSON to keep or share it (Open file… reads it back).`;
}

export function copyLink(doc: LoopDocument, say: (text: string) => void): void {
  const reason = unlinkableReason(doc);
  if (reason !== null) return say(reason);
  copy(shareUrl(doc), "Link copied", "Copy this link:", say);
}

/** Both ways to embed the loop: the widget's script tag and an iframe. */
export function copyEmbed(doc: LoopDocument, say: (text: string) => void): void {
  const reason = unlinkableReason(doc);
  if (reason !== null) return say(reason);
  const { script, iframe } = embedSnippets(queryOf(doc), location.href);
  copy(`${script}\n\n${iframe}\n`, "Embed snippets copied: a script tag and an iframe", "Copy these snippets:", say);
}
