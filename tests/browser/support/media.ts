// Just enough of EBML (WebM) and GIF to check a recorded file: its duration, frames and size.

interface Element {
  id: number;
  start: number;
  end: number;
}

function vint(bytes: Buffer, at: number, keepMarker: boolean): { value: number; length: number } {
  const first = bytes[at];
  let length = 1;
  while (length <= 8 && (first & (0x80 >> (length - 1))) === 0) length++;
  let value = keepMarker ? first : first & (0xff >> length);
  for (let i = 1; i < length; i++) value = value * 256 + bytes[at + i];
  return { value, length };
}

function children(bytes: Buffer, start: number, end: number): Element[] {
  const out: Element[] = [];
  for (let at = start; at < end;) {
    const id = vint(bytes, at, true);
    const size = vint(bytes, at + id.length, false);
    const dataStart = at + id.length + size.length;
    out.push({ id: id.value, start: dataStart, end: dataStart + size.value });
    at = dataStart + size.value;
  }
  return out;
}

const inside = (bytes: Buffer, e: Element) => children(bytes, e.start, e.end);

/** Segment Info's Duration (in TimestampScale units, ms by default), the frames in its clusters, the picture's size. */
export function readWebM(bytes: Buffer): {
  duration: number;
  scale: number;
  blocks: number;
  width: number;
  height: number;
} {
  const segment = children(bytes, 0, bytes.length).find((e) => e.id === 0x18538067)!;
  const parts = inside(bytes, segment);
  const info = inside(
    bytes,
    parts.find((e) => e.id === 0x1549a966)!,
  );
  const duration = info.find((e) => e.id === 0x4489)!;
  const scale = info.find((e) => e.id === 0x2ad7b1);
  const uint = (e: Element) => bytes.readUIntBE(e.start, e.end - e.start);
  const tracks = inside(
    bytes,
    parts.find((e) => e.id === 0x1654ae6b)!,
  );
  const video = inside(
    bytes,
    inside(bytes, tracks[0]).find((e) => e.id === 0xe0)!,
  );
  let blocks = 0;
  for (const cluster of parts.filter((e) => e.id === 0x1f43b675))
    blocks += inside(bytes, cluster).filter((e) => e.id === 0xa3 || e.id === 0xa0).length;
  return {
    duration:
      duration.end - duration.start === 8 ? bytes.readDoubleBE(duration.start) : bytes.readFloatBE(duration.start),
    scale: scale ? uint(scale) : 1e6,
    blocks,
    width: uint(video.find((e) => e.id === 0xb0)!),
    height: uint(video.find((e) => e.id === 0xba)!),
  };
}

/** The frames of a GIF (image descriptors) and their delays (1/100 s). */
export function readGIF(bytes: Buffer): { width: number; height: number; delays: number[] } {
  const width = bytes.readUInt16LE(6),
    height = bytes.readUInt16LE(8);
  let at = 13;
  if (bytes[10] & 0x80) at += 3 * (1 << ((bytes[10] & 7) + 1));
  const skipSubBlocks = () => {
    while (bytes[at] !== 0) at += bytes[at] + 1;
    at++;
  };
  const delays: number[] = [];
  let delay = 0;
  while (at < bytes.length && bytes[at] !== 0x3b) {
    if (bytes[at] === 0x21) {
      if (bytes[at + 1] === 0xf9) delay = bytes.readUInt16LE(at + 4);
      at += 2;
      skipSubBlocks();
    } else if (bytes[at] === 0x2c) {
      const packed = bytes[at + 9];
      at += 10;
      if (packed & 0x80) at += 3 * (1 << ((packed & 7) + 1));
      at++; // LZW minimum code size
      skipSubBlocks();
      delays.push(delay);
    } else throw new Error(`unexpected GIF block 0x${bytes[at].toString(16)} at ${at}`);
  }
  return { width, height, delays };
}
