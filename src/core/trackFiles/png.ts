// A grey PNG written in the core, for the track's map: 8-bit greyscale, filter 0 on every row, and
// one zlib stream (RFC 1950) holding a single fixed-Huffman deflate block (RFC 1951 §3.2.6) whose
// only matches are runs of one byte (distance 1). An occupancy map is long runs of 0 and 254, so
// this small coder shrinks it about a hundredfold without a search for matches.

import { crc32, PNG_SIGNATURE } from "../codec/pngText.ts";

/** Bits written least significant first, as deflate packs them, into a growing buffer. */
class BitWriter {
  private bytes: Uint8Array;
  private length = 0;
  private bits = 0;
  private count = 0;

  constructor(capacity: number) {
    this.bytes = new Uint8Array(Math.max(64, capacity));
  }

  /** `n` bits of `value`, low bit first (n ≤ 24). */
  write(value: number, n: number): void {
    this.bits |= value << this.count;
    this.count += n;
    while (this.count >= 8) {
      this.push(this.bits & 0xff);
      this.bits >>>= 8;
      this.count -= 8;
    }
  }

  /** A Huffman code of `n` bits, sent most significant bit first (RFC 1951 §3.1.1). */
  code(value: number, n: number): void {
    let reversed = 0;
    for (let i = 0; i < n; i++) reversed |= ((value >>> i) & 1) << (n - 1 - i);
    this.write(reversed, n);
  }

  private push(byte: number): void {
    if (this.length === this.bytes.length) {
      const grown = new Uint8Array(this.bytes.length * 2);
      grown.set(this.bytes);
      this.bytes = grown;
    }
    this.bytes[this.length++] = byte;
  }

  /** The bytes so far, the last one padded with zero bits. */
  finish(): Uint8Array {
    if (this.count > 0) this.write(0, 8 - this.count);
    return this.bytes.subarray(0, this.length);
  }
}

/** The fixed code of a literal or length symbol 0 … 287 (RFC 1951 §3.2.6). */
function symbol(out: BitWriter, s: number): void {
  if (s < 144) out.code(0x30 + s, 8);
  else if (s < 256) out.code(0x190 + s - 144, 9);
  else if (s < 280) out.code(s - 256, 7);
  else out.code(0xc0 + s - 280, 8);
}

const LENGTH_BASE = [
  3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258,
];
const LENGTH_EXTRA = [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0];

/** A match of `length` (3 … 258) bytes at distance 1: its length code, extra bits, distance code 0. */
function runMatch(out: BitWriter, length: number): void {
  let c = LENGTH_BASE.length - 1;
  while (LENGTH_BASE[c] > length) c--;
  symbol(out, 257 + c);
  if (LENGTH_EXTRA[c] > 0) out.write(length - LENGTH_BASE[c], LENGTH_EXTRA[c]);
  out.code(0, 5); // distance code 0: distance 1
}

/** Adler-32 (RFC 1950) of the bytes. */
function adler32(data: Uint8Array): number {
  let a = 1;
  let b = 0;
  for (let i = 0; i < data.length;) {
    const end = Math.min(data.length, i + 5552);
    for (; i < end; i++) {
      a += data[i];
      b += a;
    }
    a %= 65521;
    b %= 65521;
  }
  return ((b << 16) | a) >>> 0;
}

/** The zlib stream of `data`: one final fixed-Huffman block, runs as distance-1 matches. */
export function zlibRuns(data: Uint8Array): Uint8Array {
  const out = new BitWriter((data.length >>> 4) + 1024);
  out.write(0x78, 8); // CMF: deflate, 32 KiB window
  out.write(0x01, 8); // FLG: no dictionary, (CMF·256 + FLG) divisible by 31
  out.write(1, 1); // BFINAL
  out.write(1, 2); // BTYPE 01: fixed Huffman codes
  let i = 0;
  while (i < data.length) {
    const byte = data[i];
    symbol(out, byte);
    let run = 0;
    while (i + 1 + run < data.length && data[i + 1 + run] === byte) run++;
    i += 1 + run;
    while (run >= 3) {
      const length = Math.min(258, run);
      // Never leave 1 or 2 bytes after a full match when a shorter match can take them.
      const take = run - length > 0 && run - length < 3 ? run - 3 : length;
      runMatch(out, take);
      run -= take;
    }
    for (; run > 0; run--) symbol(out, byte);
  }
  symbol(out, 256); // end of block
  const body = out.finish();
  const stream = new Uint8Array(body.length + 4);
  stream.set(body);
  new DataView(stream.buffer).setUint32(body.length, adler32(data));
  return stream;
}

function chunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out, 4, 8 + data.length));
  return out;
}

/**
 * An 8-bit greyscale PNG of `pixels` (row after row, top row first, one byte a pixel).
 * @param width - pixels a row, at least 1
 * @param height - rows, at least 1
 */
export function encodeGreyPNG(width: number, height: number, pixels: Uint8Array): Uint8Array<ArrayBuffer> {
  if (
    !Number.isInteger(width) ||
    !Number.isInteger(height) ||
    width < 1 ||
    height < 1 ||
    width * height !== pixels.length
  ) {
    throw new RangeError(
      `a PNG needs whole sizes of at least 1 and width × height pixels, got ${width} × ${height} for ${pixels.length}`,
    );
  }
  const raw = new Uint8Array((width + 1) * height);
  for (let r = 0; r < height; r++) raw.set(pixels.subarray(r * width, (r + 1) * width), r * (width + 1) + 1);
  const header = new Uint8Array(13);
  const hv = new DataView(header.buffer);
  hv.setUint32(0, width);
  hv.setUint32(4, height);
  header.set([8, 0, 0, 0, 0], 8); // bit depth 8, greyscale, deflate, filter method 0, no interlace
  const parts = [PNG_SIGNATURE, chunk("IHDR", header), chunk("IDAT", zlibRuns(raw)), chunk("IEND", new Uint8Array(0))];
  const png = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    png.set(p, at);
    at += p.length;
  }
  return png;
}
