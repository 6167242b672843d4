// The Segment Info's Duration of a WebM file, read and rewritten in place. webm-muxer writes
// it as an 8-byte float (element 0x4489, size byte 0x88) in TimestampScale units (ms).

const DURATION_ID = [0x44, 0x89, 0x88];
/** The Info element sits in the file's first few hundred bytes. */
const SEARCH_BYTES = 4096;

function durationOffset(bytes: Uint8Array): number {
  const end = Math.min(bytes.length - 8, SEARCH_BYTES);
  for (let i = 0; i < end; i++) {
    if (bytes[i] === DURATION_ID[0] && bytes[i + 1] === DURATION_ID[1] && bytes[i + 2] === DURATION_ID[2]) return i + 3;
  }
  return -1;
}

/** The Duration element's value (ms), or null when the file has none. */
export function webMDuration(bytes: Uint8Array): number | null {
  const at = durationOffset(bytes);
  return at < 0 ? null : new DataView(bytes.buffer, bytes.byteOffset + at, 8).getFloat64(0, false);
}

/** Sets the Duration element to `ms`; returns whether there was one. */
export function setWebMDuration(bytes: Uint8Array, ms: number): boolean {
  const at = durationOffset(bytes);
  if (at < 0) return false;
  new DataView(bytes.buffer, bytes.byteOffset + at, 8).setFloat64(0, ms, false);
  return true;
}
