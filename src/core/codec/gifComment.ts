// GIF comment extensions (GIF89a, section 24), written and read without touching the image: a
// comment goes in right after the logical screen descriptor and its global colour table, the
// frames' bytes are copied as they are. The reader walks the blocks by their sizes (bounded by the
// file's length) and never throws.

const EXTENSION = 0x21;
const COMMENT = 0xfe;
const IMAGE = 0x2c;
const TRAILER = 0x3b;

function isGIF(bytes: Uint8Array): boolean {
  if (bytes.length < 13) return false;
  const head = String.fromCharCode(...bytes.subarray(0, 6));
  return head === "GIF89a" || head === "GIF87a";
}

/** Where the blocks begin: past the header, the screen descriptor and its colour table. */
function blocksStart(gif: Uint8Array): number {
  const flags = gif[10];
  return 13 + (flags & 0x80 ? 3 << ((flags & 7) + 1) : 0);
}

/**
 * The GIF with a comment extension holding `text` (printable ASCII, as GIF89a asks) after its
 * global colour table, marked GIF89a; every other byte as it was.
 * @throws TypeError when the bytes are not a GIF or the text is not printable ASCII
 */
export function withGIFComment(gif: Uint8Array, text: string): Uint8Array<ArrayBuffer> {
  if (!isGIF(gif) || blocksStart(gif) > gif.length) throw new TypeError("withGIFComment expects a GIF");
  if (!/^[\x20-\x7e\n]*$/.test(text)) throw new TypeError("a GIF comment must be printable ASCII");
  const start = blocksStart(gif);
  const blocks = Math.ceil(text.length / 255);
  const out = new Uint8Array(gif.length + 2 + blocks + text.length + 1);
  out.set(gif.subarray(0, start), 0);
  out.set([0x47, 0x49, 0x46, 0x38, 0x39, 0x61], 0); // GIF89a: comments are 89a's
  let at = start;
  out[at++] = EXTENSION;
  out[at++] = COMMENT;
  for (let k = 0; k < text.length; k += 255) {
    const piece = text.slice(k, k + 255);
    out[at++] = piece.length;
    for (let i = 0; i < piece.length; i++) out[at++] = piece.charCodeAt(i);
  }
  out[at++] = 0;
  out.set(gif.subarray(start), at);
  return out;
}

/** Past a chain of data sub-blocks starting at `at` (and its data's size), or -1 when it runs past the end. */
function skipSubBlocks(gif: Uint8Array, at: number): { next: number; size: number } {
  let size = 0;
  while (at < gif.length) {
    const n = gif[at];
    if (n === 0) return { next: at + 1, size };
    if (at + 1 + n > gif.length) break;
    size += n;
    at += 1 + n;
  }
  return { next: -1, size };
}

/** The data of the sub-blocks at `at`, `size` bytes in all (skipSubBlocks' figures). */
function subBlockData(gif: Uint8Array, at: number, size: number): Uint8Array {
  const data = new Uint8Array(size);
  let filled = 0;
  while (filled < size) {
    const n = gif[at];
    data.set(gif.subarray(at + 1, at + 1 + n), filled);
    filled += n;
    at += 1 + n;
  }
  return data;
}

/** What readGIFComments found: every comment, in file order, and a sentence if the file broke off. */
export interface GIFCommentReading {
  comments: string[];
  problems: string[];
}

/**
 * Every comment extension's text (as Latin-1), each up to `maxBytes`. Never throws; the work is
 * bounded by the file's length.
 */
export function readGIFComments(gif: Uint8Array, maxBytes: number): GIFCommentReading {
  const comments: string[] = [];
  const problems: string[] = [];
  if (!isGIF(gif)) return { comments, problems: ["it is not a GIF (no GIF signature)"] };
  const latin1 = new TextDecoder("latin1");
  let at = blocksStart(gif);
  while (at < gif.length) {
    const kind = gif[at];
    if (kind === TRAILER) break;
    if (kind === EXTENSION && at + 1 < gif.length) {
      const { next, size } = skipSubBlocks(gif, at + 2);
      if (next >= 0 && gif[at + 1] === COMMENT) {
        if (size > maxBytes) problems.push(`a comment holds ${size} bytes, more than the ${maxBytes} read`);
        else comments.push(latin1.decode(subBlockData(gif, at + 2, size)));
      }
      at = next;
    } else if (kind === IMAGE && at + 10 <= gif.length) {
      const flags = gif[at + 9];
      // the descriptor, its local colour table, the LZW code size, then the image data
      at = skipSubBlocks(gif, at + 10 + (flags & 0x80 ? 3 << ((flags & 7) + 1) : 0) + 1).next;
    } else {
      problems.push(`it has an unknown block (0x${kind.toString(16)}) at byte ${at}`);
      break;
    }
    if (at < 0) {
      problems.push("it is cut short (a block runs past its end)");
      break;
    }
  }
  return { comments, problems };
}
