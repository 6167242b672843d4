"""The ROS map's pixels and PNG (src/core/trackFiles/rosMap.ts's rasterise, png.ts): the two edge
rings even-odd filled at the pixel centres, and the core's own greyscale PNG encoder, ported so
that Python writes the very bytes the core writes (its fixed-Huffman, run-only deflate stream, not
zlib's, whose output differs). Numpy finds the row crossings and the runs; the arithmetic of each
crossing is the core's, operation for operation, so every pixel is the core's."""

from __future__ import annotations

import struct
import zlib

import numpy as np

__all__ = ["FREE", "OCCUPIED", "rasterise", "encode_grey_png", "zlib_runs"]

FREE = 254
OCCUPIED = 0
PNG_SIGNATURE = bytes([0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A])


def rasterise(rings: list[np.ndarray], W: int, H: int, ox: float, oy: float, res: float) -> np.ndarray:
    """(H, W) uint8: FREE where a pixel's centre has an odd number of ring crossings to its left
    in its row, rasterise()'s rule: each segment crosses the rows whose centre y is in
    [min y, max y), at x = xa + ((yc − ya)·(xb − xa))/(yb − ya)."""
    rows_all: list[np.ndarray] = []
    xs_all: list[np.ndarray] = []
    for ring in rings:
        xa = ring[:, 0]
        ya = ring[:, 1]
        xb = np.roll(xa, -1)
        yb = np.roll(ya, -1)
        keep = ya != yb
        xa, ya, xb, yb = xa[keep], ya[keep], xb[keep], yb[keep]
        swap = ya > yb
        xa, xb = np.where(swap, xb, xa), np.where(swap, xa, xb)
        ya, yb = np.where(swap, yb, ya), np.where(swap, ya, yb)
        # rowOf(y) = floor(H − 0.5 − (y − oy)/res), evaluated left to right as the core does.
        row_b = np.floor((H - 0.5) - (yb - oy) / res)
        row_a = np.floor((H - 0.5) - (ya - oy) / res)
        first = np.maximum(0.0, row_b - 1).astype(np.int64)
        last = np.minimum(float(H - 1), row_a + 1).astype(np.int64)
        span = np.maximum(0, last - first + 1)
        seg = np.repeat(np.arange(span.size), span)
        offsets = np.cumsum(span) - span
        r = first[seg] + (np.arange(seg.size) - offsets[seg])
        yc = oy + ((H - r.astype(np.float64)) - 0.5) * res
        a, b = ya[seg], yb[seg]
        hit = (yc >= a) & (yc < b)
        seg, r, yc = seg[hit], r[hit], yc[hit]
        x = xa[seg] + ((yc - ya[seg]) * (xb[seg] - xa[seg])) / (yb[seg] - ya[seg])
        rows_all.append(r)
        xs_all.append(x)
    r = np.concatenate(rows_all)
    x = np.concatenate(xs_all)
    order = np.lexsort((x, r))
    r, x = r[order], x[order]
    pixels = np.zeros((H, W), dtype=np.uint8)  # OCCUPIED = 0
    if r.size == 0:
        return pixels
    # Each row's crossings in order; pairs (0, 1), (2, 3), … of each row (an odd last one unpaired).
    starts = np.flatnonzero(np.r_[True, r[1:] != r[:-1]])
    rank = np.arange(r.size) - np.repeat(starts, np.diff(np.r_[starts, r.size]))
    count = np.repeat(np.diff(np.r_[starts, r.size]), np.diff(np.r_[starts, r.size]))
    i = np.flatnonzero((rank % 2 == 0) & (rank + 1 < count))
    c0 = np.maximum(0.0, np.ceil((x[i] - ox) / res - 0.5))
    c1 = np.minimum(float(W), np.ceil((x[i + 1] - ox) / res - 0.5))
    for row, a, b in zip(r[i].tolist(), c0.tolist(), c1.tolist()):
        if b > a:
            pixels[row, int(a) : int(b)] = FREE
    return pixels


def _reverse(value: int, n: int) -> int:
    out = 0
    for i in range(n):
        out |= ((value >> i) & 1) << (n - 1 - i)
    return out


def _symbol_code(s: int) -> tuple[int, int]:
    """The fixed code of a literal or length symbol (RFC 1951 §3.2.6), bit-reversed for LSB-first packing."""
    if s < 144:
        return _reverse(0x30 + s, 8), 8
    if s < 256:
        return _reverse(0x190 + s - 144, 9), 9
    if s < 280:
        return _reverse(s - 256, 7), 7
    return _reverse(0xC0 + s - 280, 8), 8


_LENGTH_BASE = [3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258]
_LENGTH_EXTRA = [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0]
_LITERAL = [_symbol_code(s) for s in range(288)]


def _match_code(length: int) -> tuple[int, int]:
    """runMatch(length): the length symbol, its extra bits, then distance code 0 (5 zero bits)."""
    c = len(_LENGTH_BASE) - 1
    while _LENGTH_BASE[c] > length:
        c -= 1
    value, n = _LITERAL[257 + c]
    if _LENGTH_EXTRA[c] > 0:
        value |= (length - _LENGTH_BASE[c]) << n
        n += _LENGTH_EXTRA[c]
    return value, n + 5


_MATCH = {length: _match_code(length) for length in range(3, 259)}


def zlib_runs(data: bytes) -> bytes:
    """png.ts's zlibRuns: one final fixed-Huffman block, each run of a byte as the byte and then
    distance-1 matches (never leaving 1 or 2 bytes after a full match when a shorter one can take
    them), then Adler-32."""
    arr = np.frombuffer(data, dtype=np.uint8)
    out = bytearray(b"\x78\x01")  # CMF, FLG
    acc = 1 | (1 << 1)  # BFINAL, BTYPE 01
    nacc = 3
    codes: list[tuple[int, int]] = []
    if arr.size:
        starts = np.flatnonzero(np.r_[True, arr[1:] != arr[:-1]])
        lengths = np.diff(np.r_[starts, arr.size])
        for byte, length in zip(arr[starts].tolist(), lengths.tolist()):
            literal = _LITERAL[byte]
            codes.append(literal)
            run = length - 1
            while run >= 3:
                m = min(258, run)
                take = run - 3 if 0 < run - m < 3 else m
                codes.append(_MATCH[take])
                run -= take
            for _ in range(run):
                codes.append(literal)
    codes.append(_LITERAL[256])  # end of block
    for value, n in codes:
        acc |= value << nacc
        nacc += n
        if nacc >= 64:
            out += (acc & 0xFFFFFFFFFFFFFFFF).to_bytes(8, "little")
            acc >>= 64
            nacc -= 64
    out += acc.to_bytes((nacc + 7) // 8, "little")
    out += struct.pack(">I", zlib.adler32(data))
    return bytes(out)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode_grey_png(pixels: np.ndarray) -> bytes:
    """An 8-bit greyscale PNG of (H, W) uint8 pixels, top row first: filter 0 on every row."""
    H, W = pixels.shape
    raw = np.zeros((H, W + 1), dtype=np.uint8)
    raw[:, 1:] = pixels
    header = struct.pack(">II", W, H) + bytes([8, 0, 0, 0, 0])
    return PNG_SIGNATURE + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib_runs(raw.tobytes())) + _chunk(b"IEND", b"")
