"""seedrandom 3.0.5's default generator (ARC4), exactly as npm's ``seedrandom`` computes it.

The key is mixed from the seed's UTF-16 code units (what JavaScript's ``charCodeAt`` gives), the
256-byte key schedule runs, the first 256 bytes of the stream are dropped (RC4-drop[256]), and
each double is assembled from 7 or more stream bytes into 52 significant bits, as
``node_modules/seedrandom/seedrandom.js`` does it. A numeric seed is JavaScript's
``String(number)`` followed by ``"\\0"`` (seedrandom's ``flatten``), so ``seedrandom(5)`` and
``seedrandom("5")`` differ, as they do in JavaScript.
"""

from __future__ import annotations

from typing import Union

from ._jsnum import js_string

__all__ = ["ARC4", "SeedRandom", "seedrandom", "utf16_units"]

_WIDTH = 256
_MASK = 255
_START_DENOM = 2**48  # width ** chunks
_SIGNIFICANCE = 2**52
_OVERFLOW = 2**53


def utf16_units(text: str) -> list[int]:
    """The UTF-16 code units of ``text``, as JavaScript's ``charCodeAt`` gives them."""
    data = text.encode("utf-16-le", "surrogatepass")
    return [data[k] | (data[k + 1] << 8) for k in range(0, len(data), 2)]


def _mixkey(units: list[int]) -> list[int]:
    """seedrandom's mixkey: the key (at most 256 numbers) from the seed's code units."""
    key: list[int] = []
    smear = 0
    for j, code in enumerate(units):
        slot = j & _MASK
        # key[slot] is undefined on the first pass: undefined * 19 is NaN, and NaN ^ smear is smear.
        old = key[slot] if slot < len(key) else 0
        smear ^= old * 19
        value = (smear + code) & _MASK
        if slot < len(key):
            key[slot] = value
        else:
            key.append(value)
    return key


class ARC4:
    """The ARC4 stream of seedrandom.js for a key of at most 256 numbers in [0, 256)."""

    __slots__ = ("i", "j", "S")

    def __init__(self, key: list[int]) -> None:
        if not key:
            key = [0]
        keylen = len(key)
        s = list(range(_WIDTH))
        j = 0
        for i in range(_WIDTH):
            t = s[i]
            j = (j + key[i % keylen] + t) & _MASK
            s[i] = s[j]
            s[j] = t
        self.S = s
        self.i = 0
        self.j = 0
        self.bytes(_WIDTH)  # RC4-drop[256]

    def bytes(self, count: int) -> list[int]:
        """The next ``count`` outputs of the stream."""
        s = self.S
        i = self.i
        j = self.j
        out = [0] * count
        for k in range(count):
            i = (i + 1) & _MASK
            t = s[i]
            j = (j + t) & _MASK
            sj = s[j]
            s[i] = sj
            s[j] = t
            out[k] = s[(sj + t) & _MASK]
        self.i = i
        self.j = j
        return out

    def g(self, count: int) -> int:
        """seedrandom's ``g``: the next ``count`` outputs as one number, first byte highest."""
        r = 0
        for b in self.bytes(count):
            r = r * _WIDTH + b
        return r


class SeedRandom:
    """A seeded stream of doubles in [0, 1): calling it is JavaScript's ``seedrandom(seed)()``."""

    __slots__ = ("_arc4", "_buffer", "_pos", "_chunk")

    def __init__(self, seed: Union[str, int, float]) -> None:
        if isinstance(seed, bool) or not isinstance(seed, (str, int, float)):
            raise TypeError(f"seed must be a string or a number, got {type(seed).__name__}")
        text = seed if isinstance(seed, str) else js_string(float(seed)) + "\0"
        self._arc4 = ARC4(_mixkey(utf16_units(text)))
        self._buffer: list[int] = []
        self._pos = 0
        self._chunk = 64

    def _byte(self) -> int:
        if self._pos >= len(self._buffer):
            self._buffer = self._arc4.bytes(self._chunk)
            self._pos = 0
        b = self._buffer[self._pos]
        self._pos += 1
        return b

    def __call__(self) -> float:
        """The next double, exactly as seedrandom's ``prng()``."""
        buf = self._buffer
        pos = self._pos
        if pos + 16 > len(buf):
            # Refill keeping the bytes not yet used, so that the fast path below has 16 bytes.
            rest = buf[pos:]
            buf = self._buffer = rest + self._arc4.bytes(self._chunk)
            self._chunk = min(2 * self._chunk, 8192)
            pos = 0
        n = ((((buf[pos] * 256 + buf[pos + 1]) * 256 + buf[pos + 2]) * 256 + buf[pos + 3]) * 256 + buf[pos + 4]) * 256 + buf[
            pos + 5
        ]
        pos += 6
        d = _START_DENOM
        x = 0
        while n < _SIGNIFICANCE:
            n = (n + x) * _WIDTH
            d *= _WIDTH
            if pos >= len(buf):
                self._buffer = buf = self._arc4.bytes(self._chunk)
                pos = 0
            x = buf[pos]
            pos += 1
        while n >= _OVERFLOW:
            n //= 2
            d //= 2
            x >>= 1
        self._pos = pos
        # n + x < 2^53 and d is a power of two: the quotient is exact, as in JavaScript.
        return (n + x) / d

    def int32(self) -> int:
        """seedrandom's ``prng.int32()``."""
        v = self.g(4)
        return v - (1 << 32) if v >= (1 << 31) else v

    def quick(self) -> float:
        """seedrandom's ``prng.quick()``: 32 bits."""
        return self.g(4) / 0x100000000

    def g(self, count: int) -> int:
        r = 0
        for _ in range(count):
            r = r * _WIDTH + self._byte()
        return r


def seedrandom(seed: Union[str, int, float]) -> SeedRandom:
    """npm seedrandom 3.0.5's ``seedrandom(seed)``: a function returning doubles in [0, 1)."""
    return SeedRandom(seed)
