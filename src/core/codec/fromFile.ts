// Any file this project writes, read back into the loop it came from: a JSON export, an SVG or
// PNG with its metadata, a video or GIF with its comment, a table with its link line. The file
// comes from anywhere: this never throws, never runs or expands anything (an SVG is searched as
// text, never parsed as a document; no entity beyond XML's five is read; no chunk is inflated),
// bounds its work by the file's size, and gives the whole state or nothing.

import { fromJSON, MAX_JSON_LENGTH, type ParsedJSON } from "./fromJSON.ts";
import { COMMENT_PREFIX, META_KEYWORD, SVG_JSON, SVG_LINK, readLink, readXmlText } from "./fileMeta.ts";
import { readGIFComments } from "./gifComment.ts";
import { PNG_SIGNATURE, readPNGText } from "./pngText.ts";
import { readVideoComment } from "./videoTags.ts";

/** What fromFile read: the state (or nulls and why), what the file is and where the loop was. */
export interface ParsedFile extends ParsedJSON {
  /** What the file is, by its content: "JSON", "SVG", "PNG", "GIF", "WebM", "MP4", "CSV" or "file". */
  kind: string;
  /** Where the state came from: the file's JSON, its share link, or null when it was refused. */
  from: "json" | "link" | null;
}

/** Largest file read, in bytes. */
export const MAX_FILE_BYTES = 512 * 1024 * 1024;
/** Largest text a file's metadata may hold, in bytes (fromJSON reads 32 M characters at most). */
const MAX_TEXT_BYTES = 3 * MAX_JSON_LENGTH;
/** Largest text file read (an SVG of 100 000 random points with its JSON is about 30 MB). */
const MAX_TEXT_FILE_BYTES = 128 * 1024 * 1024;

function refused(kind: string, why: string): ParsedFile {
  return { params: null, seed: null, viaPoints: null, problems: [why], kind, from: null };
}

function startsWith(bytes: Uint8Array, prefix: readonly number[], at = 0): boolean {
  return bytes.length >= at + prefix.length && prefix.every((b, i) => bytes[at + i] === b);
}

/** The kind of a file by its first bytes, or null for text. */
function binaryKind(bytes: Uint8Array): string | null {
  if (startsWith(bytes, [...PNG_SIGNATURE])) return "PNG";
  if (startsWith(bytes, [0x47, 0x49, 0x46, 0x38])) return "GIF";
  if (startsWith(bytes, [0x1a, 0x45, 0xdf, 0xa3])) return "WebM";
  if (startsWith(bytes, [0x66, 0x74, 0x79, 0x70], 4)) return "MP4";
  return null;
}

/** The loop from a file's texts: its JSON when there is one (edits and all), else its link. */
function fromTexts(kind: string, json: string | null, link: string | null, problems: string[]): ParsedFile {
  if (json !== null) {
    const parsed = fromJSON(json);
    if (parsed.params === null) return refused(kind, `this ${kind}'s loop JSON cannot be read: ${parsed.problems[0]}`);
    return { ...parsed, problems: [...problems, ...parsed.problems], kind, from: "json" };
  }
  if (link !== null) {
    const parsed = readLink(link, `this ${kind}'s share link`);
    if (parsed.params === null) return refused(kind, parsed.problems[0]);
    return { ...parsed, problems: [...problems, ...parsed.problems], kind, from: "link" };
  }
  return refused(kind, `this ${kind} was not made by Quintic Loops${problems.length > 0 ? ` (${problems[0]})` : ""}`);
}

function fromPNG(bytes: Uint8Array): ParsedFile {
  const { texts, problems } = readPNGText(bytes, META_KEYWORD, MAX_TEXT_BYTES);
  const json = texts.find((t) => t.trimStart().startsWith("{")) ?? null;
  const link = texts.find((t) => !t.trimStart().startsWith("{")) ?? null;
  if (json === null && link === null && problems.length === 0) {
    return refused("PNG", `this PNG was not made by Quintic Loops (it carries no ${META_KEYWORD} text)`);
  }
  return fromTexts("PNG", json, link, problems);
}

/** A link or JSON held as a comment (GIF, WebM, MP4): JSON when it is one, else a link. */
function fromComment(kind: string, comments: readonly string[], problems: string[]): ParsedFile {
  const ours = comments.map((c) => c.trim()).filter((c) => c.startsWith("{") || /(^|[?&])seed=/.test(c));
  if (ours.length === 0 && problems.length === 0) {
    return refused(kind, `this ${kind} was not made by Quintic Loops (it carries no share link)`);
  }
  const json = ours.find((c) => c.startsWith("{")) ?? null;
  return fromTexts(kind, json, json === null ? (ours[0] ?? null) : null, problems);
}

/** The text of the first `<name>…</name>` inside the SVG's <metadata>, XML-unescaped. */
function svgElement(metadata: string, name: string): string | null | Error {
  const open = metadata.indexOf(`<${name}>`);
  if (open < 0) return null;
  const from = open + name.length + 2;
  const close = metadata.indexOf(`</${name}>`, from);
  if (close < 0) return new Error(`its <${name}> is not closed`);
  return readXmlText(metadata.slice(from, close));
}

function fromSVG(text: string): ParsedFile {
  const start = text.indexOf("<metadata");
  const end = start < 0 ? -1 : text.indexOf("</metadata>", start);
  if (start < 0 || end < 0) return refused("SVG", "this SVG was not made by Quintic Loops (it has no metadata)");
  const metadata = text.slice(start, end);
  const json = svgElement(metadata, SVG_JSON);
  const link = svgElement(metadata, SVG_LINK);
  for (const value of [json, link]) {
    if (value instanceof Error) return refused("SVG", `this SVG's metadata cannot be read: ${value.message}`);
  }
  if (json === null && link === null) {
    return refused("SVG", "this SVG was not made by Quintic Loops (its metadata holds no loop)");
  }
  return fromTexts("SVG", json as string | null, link as string | null, []);
}

function fromText(text: string): ParsedFile {
  const head = text.trimStart();
  if (head.startsWith("{")) {
    const parsed = fromJSON(text);
    return { ...parsed, kind: "JSON", from: parsed.params === null ? null : "json" };
  }
  if (head.startsWith(COMMENT_PREFIX)) {
    const line = head.slice(COMMENT_PREFIX.length, head.search(/\r?\n|$/));
    return fromTexts("CSV", null, line, []);
  }
  if (head.startsWith("<") && /<svg[\s>]/.test(head.slice(0, 65536))) return fromSVG(text);
  if (/^[^\n]{0,2000},/.test(head))
    return refused(
      "CSV",
      "this CSV was not made by Quintic Loops or carries no link (its first line is no “# quintic-loops:” comment)",
    );
  return refused(
    "file",
    "this file is not one Quintic Loops writes (JSON, SVG, PNG, GIF, WebM, MP4 or a CSV with its link)",
  );
}

/**
 * Reads any file Quintic Loops writes back into the state it describes, for generate: a JSON
 * export (fromJSON), an SVG's or PNG's metadata, a WebM's, MP4's or GIF's comment, a table's
 * `# quintic-loops:` line. Where a file holds the JSON, edits are read from it; else from the link.
 * Never throws: a file without a loop gives nulls and one sentence ("this PNG was not made by
 * Quintic Loops"); values out of range are corrected as a link's are, each with a sentence.
 *
 * @param file - the file's bytes, or its text
 * @returns params, seed and viaPoints (or nulls), the problems, the file's kind and where the loop was
 * @example
 * const parsed = fromFile(new Uint8Array(await file.arrayBuffer()));
 * if (parsed.params !== null && parsed.seed !== null) show(generate(parsed.params, parsed.seed, parsed.viaPoints));
 * else notice(parsed.problems[0]);
 */
export function fromFile(file: Uint8Array | string): ParsedFile {
  try {
    if (typeof file === "string") return fromText(file);
    if (!(file instanceof Uint8Array))
      return refused("file", "fromFile expects the file's bytes (a Uint8Array) or its text");
    if (file.length > MAX_FILE_BYTES) {
      return refused("file", `the file is ${file.length} bytes, more than the ${MAX_FILE_BYTES} read`);
    }
    const kind = binaryKind(file);
    if (kind === "PNG") return fromPNG(file);
    if (kind === "GIF") {
      const { comments, problems } = readGIFComments(file, MAX_TEXT_BYTES);
      return fromComment("GIF", comments, problems);
    }
    if (kind === "WebM" || kind === "MP4") {
      const { comments, problems } = readVideoComment(file, kind, MAX_TEXT_BYTES);
      return fromComment(kind, comments, problems);
    }
    if (file.length > MAX_TEXT_FILE_BYTES) {
      return refused("file", `the file is ${file.length} bytes, more than the ${MAX_TEXT_FILE_BYTES} read as text`);
    }
    return fromText(new TextDecoder().decode(file));
  } catch {
    // Not expected; still never an exception for the caller.
    return refused("file", "the file could not be read");
  }
}
