// The text tags of a recorded lap, read back: a WebM's Tags (Matroska SimpleTag strings) and
// attached JSON files (Attachments, application/json: a loop no link can hold), and an MP4's udta (iTunes-style ilst items and QuickTime ©-strings). Elements and boxes are walked by
// their sizes, never read past the file's end, nested at most a few deep; nothing is decoded but
// the tags' UTF-8 strings. Never throws.

/** What readVideoComment found: every tag string, in file order, and why a walk stopped. */
export interface VideoTagReading {
  comments: string[];
  problems: string[];
}

const utf8 = new TextDecoder();

// --- WebM (EBML) ---

const SEGMENT = 0x18538067;
const TAGS = 0x1254c367;
const TAG = 0x7373;
const SIMPLE_TAG = 0x67c8;
const TAG_STRING = 0x4487;
const ATTACHMENTS = 0x1941a469;
const ATTACHED_FILE = 0x61a7;
const FILE_MEDIA_TYPE = 0x4660;
const FILE_DATA = 0x465c;

/** An EBML variable-length integer at `at`: its value (marker kept for IDs) and its length. */
function vint(
  bytes: Uint8Array,
  at: number,
  keepMarker: boolean,
): { value: number; length: number; unknown: boolean } | null {
  if (at >= bytes.length) return null;
  const first = bytes[at];
  let length = 1;
  while (length <= 8 && (first & (0x80 >> (length - 1))) === 0) length++;
  if (length > 8 || at + length > bytes.length) return null;
  let value = keepMarker ? first : first & (0xff >> length);
  let allOnes = value === 0xff >> length;
  for (let i = 1; i < length; i++) {
    value = value * 256 + bytes[at + i];
    if (bytes[at + i] !== 0xff) allOnes = false;
  }
  return { value, length, unknown: !keepMarker && allOnes };
}

interface Element {
  id: number;
  data: number;
  end: number;
}

/** The elements directly inside [from, to), each clipped to `to`; an unknown size runs to `to`. */
function* children(bytes: Uint8Array, from: number, to: number): Generator<Element> {
  let at = from;
  while (at < to) {
    const id = vint(bytes, at, true);
    if (id === null) return;
    const size = vint(bytes, at + id.length, false);
    if (size === null) return;
    const data = at + id.length + size.length;
    const end = size.unknown ? to : Math.min(to, data + size.value);
    yield { id: id.value, data, end };
    if (size.unknown && id.value !== SEGMENT) return; // an unsized cluster: nothing to skip to
    at = end;
  }
}

function readWebM(bytes: Uint8Array, maxBytes: number, found: VideoTagReading): void {
  for (const top of children(bytes, 0, bytes.length)) {
    if (top.id !== SEGMENT) continue;
    for (const level1 of children(bytes, top.data, top.end)) {
      if (level1.id === ATTACHMENTS) readAttachments(bytes, level1, maxBytes, found);
      if (level1.id !== TAGS) continue;
      for (const tag of children(bytes, level1.data, level1.end)) {
        if (tag.id !== TAG) continue;
        for (const simple of children(bytes, tag.data, tag.end)) {
          if (simple.id !== SIMPLE_TAG) continue;
          for (const field of children(bytes, simple.data, simple.end)) {
            if (field.id !== TAG_STRING) continue;
            if (field.end - field.data > maxBytes)
              found.problems.push(`a tag holds more than the ${maxBytes} bytes read`);
            else found.comments.push(utf8.decode(bytes.subarray(field.data, field.end)));
          }
        }
      }
    }
    return;
  }
  found.problems.push("it has no Segment");
}

/** The attached JSON files among a WebM's attachments, as strings (others are skipped). */
function readAttachments(bytes: Uint8Array, attachments: Element, maxBytes: number, found: VideoTagReading): void {
  for (const file of children(bytes, attachments.data, attachments.end)) {
    if (file.id !== ATTACHED_FILE) continue;
    let type = "";
    let data: Element | null = null;
    for (const field of children(bytes, file.data, file.end)) {
      if (field.id === FILE_MEDIA_TYPE && field.end - field.data <= 255)
        type = utf8.decode(bytes.subarray(field.data, field.end));
      else if (field.id === FILE_DATA) data = field;
    }
    if (type !== "application/json" || data === null) continue;
    if (data.end - data.data > maxBytes)
      found.problems.push(`an attached file holds more than the ${maxBytes} bytes read`);
    else found.comments.push(utf8.decode(bytes.subarray(data.data, data.end)));
  }
}

// --- MP4 (ISO BMFF) ---

function fourCC(bytes: Uint8Array, at: number): string {
  return String.fromCharCode(bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]);
}

interface Box {
  type: string;
  data: number;
  end: number;
}

/** The boxes directly inside [from, to), each clipped to `to`. */
function* boxes(bytes: Uint8Array, from: number, to: number): Generator<Box> {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = from;
  while (at + 8 <= to) {
    let size = view.getUint32(at);
    const type = fourCC(bytes, at + 4);
    let data = at + 8;
    if (size === 1) {
      if (at + 16 > to) return;
      size = view.getUint32(at + 8) * 4294967296 + view.getUint32(at + 12);
      data = at + 16;
    } else if (size === 0) size = to - at;
    if (size < data - at) return;
    const end = Math.min(to, at + size);
    yield { type, data, end };
    at = end;
  }
}

function readMP4(bytes: Uint8Array, maxBytes: number, found: VideoTagReading): void {
  const text = (from: number, to: number) => {
    if (to - from > maxBytes) found.problems.push(`a tag holds more than the ${maxBytes} bytes read`);
    else if (to > from) found.comments.push(utf8.decode(bytes.subarray(from, to)));
  };
  for (const moov of boxes(bytes, 0, bytes.length)) {
    if (moov.type !== "moov") continue;
    for (const udta of boxes(bytes, moov.data, moov.end)) {
      if (udta.type !== "udta") continue;
      for (const item of boxes(bytes, udta.data, udta.end)) {
        if (item.type === "meta") {
          // a full box: version and flags before its children
          for (const ilst of boxes(bytes, item.data + 4, item.end)) {
            if (ilst.type !== "ilst") continue;
            for (const entry of boxes(bytes, ilst.data, ilst.end)) {
              for (const data of boxes(bytes, entry.data, entry.end)) {
                // type indicator 1: UTF-8 text, after 4 bytes of type and 4 of locale
                if (data.type === "data" && data.end - data.data >= 8 && bytes[data.data + 3] === 1)
                  text(data.data + 8, data.end);
              }
            }
          }
        } else if (item.type.charCodeAt(0) === 0xa9 && item.end - item.data >= 4) {
          // QuickTime: a 16-bit length and language, then the text
          const length = (bytes[item.data] << 8) | bytes[item.data + 1];
          text(item.data + 4, Math.min(item.end, item.data + 4 + length));
        }
      }
    }
    return;
  }
  found.problems.push("it has no moov box (the index that holds its tags)");
}

/**
 * The text tags of a WebM (every SimpleTag's TagString) or an MP4 (udta's ilst texts and ©
 * strings), each up to `maxBytes`. Never throws; the work is bounded by the file's length.
 */
export function readVideoComment(bytes: Uint8Array, kind: "WebM" | "MP4", maxBytes: number): VideoTagReading {
  const found: VideoTagReading = { comments: [], problems: [] };
  try {
    if (kind === "WebM") readWebM(bytes, maxBytes, found);
    else readMP4(bytes, maxBytes, found);
  } catch {
    found.problems.push("its tags could not be read");
  }
  return found;
}
