// PNG text chunks (iTXt, PNG spec 11.3.4.5), written and read without touching the image: new
// chunks go in after IHDR with their CRCs, the image data's bytes are copied as they are. The
// reader walks the chunks by their lengths (bounded by the file's size), checks the CRC of every
// chunk it reads, never inflates anything and never throws.

/** The eight bytes every PNG begins with. */
export const PNG_SIGNATURE = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a);

let table: Uint32Array | null = null;

function crcTable(): Uint32Array {
  if (table !== null) return table;
  table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
}

/** The CRC-32 of PNG (and zlib, gzip) over bytes[start, end). */
export function crc32(bytes: Uint8Array, start = 0, end = bytes.length): number {
  const t = crcTable();
  let c = 0xffffffff;
  for (let i = start; i < end; i++) c = t[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** One iTXt chunk's fields: a Latin-1 keyword (1–79 characters) and UTF-8 text. */
export interface PNGText {
  keyword: string;
  /** The translated keyword, for people (UTF-8); may be empty. */
  label: string;
  text: string;
}

function isPNG(bytes: Uint8Array): boolean {
  return bytes.length >= 8 && PNG_SIGNATURE.every((b, i) => bytes[i] === b);
}

function u32(bytes: Uint8Array, at: number): number {
  return ((bytes[at] << 24) | (bytes[at + 1] << 16) | (bytes[at + 2] << 8) | bytes[at + 3]) >>> 0;
}

function typeName(bytes: Uint8Array, at: number): string {
  return String.fromCharCode(bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]);
}

function iTXtChunk(entry: PNGText): Uint8Array {
  if (!/^[\x20-\x7e]{1,79}$/.test(entry.keyword) || entry.keyword !== entry.keyword.trim()) {
    throw new TypeError(`a PNG keyword must be 1 to 79 printable characters, got ${JSON.stringify(entry.keyword)}`);
  }
  const utf8 = new TextEncoder();
  const keyword = utf8.encode(entry.keyword);
  const label = utf8.encode(entry.label);
  const text = utf8.encode(entry.text);
  // keyword NUL, compression flag 0, method 0, language "" NUL, label NUL, text
  const length = keyword.length + 3 + 1 + label.length + 1 + text.length;
  const chunk = new Uint8Array(12 + length);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, length);
  chunk.set([0x69, 0x54, 0x58, 0x74], 4); // "iTXt"
  let at = 8;
  chunk.set(keyword, at);
  at += keyword.length + 4; // NUL, flag 0, method 0, language "" then its NUL
  chunk.set(label, at);
  at += label.length + 1;
  chunk.set(text, at);
  view.setUint32(8 + length, crc32(chunk, 4, 8 + length));
  return chunk;
}

/**
 * The PNG with iTXt chunks added right after IHDR; every other byte as it was.
 * @throws TypeError when the bytes are not a PNG beginning with IHDR, or a keyword is not one
 */
export function withPNGText(png: Uint8Array, entries: readonly PNGText[]): Uint8Array<ArrayBuffer> {
  if (!isPNG(png) || png.length < 33 || typeName(png, 12) !== "IHDR" || u32(png, 8) !== 13) {
    throw new TypeError("withPNGText expects a PNG (signature, then IHDR)");
  }
  const chunks = entries.map(iTXtChunk);
  const afterIHDR = 8 + 12 + 13;
  const out = new Uint8Array(png.length + chunks.reduce((sum, c) => sum + c.length, 0));
  out.set(png.subarray(0, afterIHDR), 0);
  let at = afterIHDR;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  out.set(png.subarray(afterIHDR), at);
  return out;
}

/** What readPNGText found: the texts of the keyword, in file order, and what it skipped. */
export interface PNGTextReading {
  texts: string[];
  /** Sentences for chunks of the keyword not read (a bad CRC, compressed, not UTF-8) or a broken file. */
  problems: string[];
}

/**
 * The text of every iTXt chunk with this keyword, CRC checked, up to `maxBytes` of text each.
 * Never throws; work is bounded by the file's length (chunks are skipped by their lengths).
 */
export function readPNGText(png: Uint8Array, keyword: string, maxBytes: number): PNGTextReading {
  const texts: string[] = [];
  const problems: string[] = [];
  if (!isPNG(png)) return { texts, problems: ["it is not a PNG (no PNG signature)"] };
  const key = new TextEncoder().encode(keyword);
  const utf8 = new TextDecoder("utf-8", { fatal: true });
  let at = 8;
  while (at + 12 <= png.length) {
    const length = u32(png, at);
    const type = typeName(png, at + 4);
    const data = at + 8;
    if (length > 0x7fffffff || data + length + 4 > png.length) {
      problems.push(`its ${JSON.stringify(type)} chunk claims ${length} bytes, past the file's end`);
      break;
    }
    const end = data + length;
    if (
      type === "iTXt" &&
      length > key.length &&
      key.every((b, i) => png[data + i] === b) &&
      png[data + key.length] === 0
    ) {
      const where = `a ${keyword} text chunk`;
      if (crc32(png, at + 4, end) !== u32(png, end))
        problems.push(`${where} has a wrong CRC (the file was changed or cut)`);
      else if (png[data + key.length + 1] !== 0) problems.push(`${where} is compressed, which no export writes`);
      else {
        // past keyword NUL, flag, method: the language tag and the label, each ending in NUL
        let p = data + key.length + 3;
        for (let field = 0; field < 2 && p <= end; field++) {
          const nul = png.subarray(p, end).indexOf(0);
          p = nul < 0 ? end + 1 : p + nul + 1;
        }
        if (p > end) problems.push(`${where} is malformed (its fields are not terminated)`);
        else if (end - p > maxBytes) problems.push(`${where} holds ${end - p} bytes, more than the ${maxBytes} read`);
        else {
          try {
            texts.push(utf8.decode(png.subarray(p, end)));
          } catch {
            problems.push(`${where} is not UTF-8 text`);
          }
        }
      }
    }
    if (type === "IEND") break;
    at = end + 4;
  }
  return { texts, problems };
}
