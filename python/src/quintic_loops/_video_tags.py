"""The text tags of a recorded lap, read back (src/core/codec/videoTags.ts, with its sentences): a
WebM's Tags (Matroska SimpleTag strings) and attached JSON files (Attachments, application/json: a
loop no link can hold), and an MP4's udta (iTunes-style ilst items and QuickTime ©-strings).
Elements and boxes are walked by their sizes, never read past the file's end, nested at most a few
deep; nothing is decoded but the tags' UTF-8 strings. Never raises.
"""

from __future__ import annotations

from typing import Iterator, NamedTuple, Optional

__all__ = ["read_video_comment"]

_SEGMENT = 0x18538067
_TAGS = 0x1254C367
_TAG = 0x7373
_SIMPLE_TAG = 0x67C8
_TAG_STRING = 0x4487
_ATTACHMENTS = 0x1941A469
_ATTACHED_FILE = 0x61A7
_FILE_MEDIA_TYPE = 0x4660
_FILE_DATA = 0x465C


def _utf8(data: bytes) -> str:
    """TextDecoder's UTF-8: invalid bytes replaced, a leading byte order mark dropped."""
    text = data.decode("utf-8", "replace")
    return text[1:] if text.startswith("\ufeff") else text


class _Part(NamedTuple):
    id: object  # an EBML ID (int) or an MP4 box type (str)
    data: int
    end: int


def _vint(b: bytes, at: int, keep_marker: bool) -> Optional[tuple[int, int, bool]]:
    """An EBML variable-length integer at ``at``: its value (marker kept for IDs), its length,
    and whether it is the unknown size (all value bits 1)."""
    if at >= len(b):
        return None
    first = b[at]
    length = 1
    while length <= 8 and (first & (0x80 >> (length - 1))) == 0:
        length += 1
    if length > 8 or at + length > len(b):
        return None
    value = first if keep_marker else first & (0xFF >> length)
    all_ones = value == 0xFF >> length
    for i in range(1, length):
        value = value * 256 + b[at + i]
        if b[at + i] != 0xFF:
            all_ones = False
    return value, length, (not keep_marker) and all_ones


def _children(b: bytes, start: int, to: int) -> Iterator[_Part]:
    """The elements directly inside [start, to), each clipped to ``to``; an unknown size runs to ``to``."""
    at = start
    while at < to:
        ident = _vint(b, at, True)
        if ident is None:
            return
        size = _vint(b, at + ident[1], False)
        if size is None:
            return
        data = at + ident[1] + size[1]
        end = to if size[2] else min(to, data + size[0])
        yield _Part(ident[0], data, end)
        if size[2] and ident[0] != _SEGMENT:
            return  # an unsized cluster: nothing to skip to
        at = end


def _read_attachments(b: bytes, attachments: _Part, max_bytes: int, comments: list[str], problems: list[str]) -> None:
    for f in _children(b, attachments.data, attachments.end):
        if f.id != _ATTACHED_FILE:
            continue
        kind = ""
        data: Optional[_Part] = None
        for fld in _children(b, f.data, f.end):
            if fld.id == _FILE_MEDIA_TYPE and fld.end - fld.data <= 255:
                kind = _utf8(b[fld.data : fld.end])
            elif fld.id == _FILE_DATA:
                data = fld
        if kind != "application/json" or data is None:
            continue
        if data.end - data.data > max_bytes:
            problems.append(f"an attached file holds more than the {max_bytes} bytes read")
        else:
            comments.append(_utf8(b[data.data : data.end]))


def _read_webm(b: bytes, max_bytes: int, comments: list[str], problems: list[str]) -> None:
    for top in _children(b, 0, len(b)):
        if top.id != _SEGMENT:
            continue
        for level1 in _children(b, top.data, top.end):
            if level1.id == _ATTACHMENTS:
                _read_attachments(b, level1, max_bytes, comments, problems)
            if level1.id != _TAGS:
                continue
            for tag in _children(b, level1.data, level1.end):
                if tag.id != _TAG:
                    continue
                for simple in _children(b, tag.data, tag.end):
                    if simple.id != _SIMPLE_TAG:
                        continue
                    for fld in _children(b, simple.data, simple.end):
                        if fld.id != _TAG_STRING:
                            continue
                        if fld.end - fld.data > max_bytes:
                            problems.append(f"a tag holds more than the {max_bytes} bytes read")
                        else:
                            comments.append(_utf8(b[fld.data : fld.end]))
        return
    problems.append("it has no Segment")


def _boxes(b: bytes, start: int, to: int) -> Iterator[_Part]:
    """The boxes directly inside [start, to), each clipped to ``to``."""
    at = start
    while at + 8 <= to:
        size = int.from_bytes(b[at : at + 4], "big")
        kind = b[at + 4 : at + 8].decode("latin-1")
        data = at + 8
        if size == 1:
            if at + 16 > to:
                return
            size = int.from_bytes(b[at + 8 : at + 16], "big")
            data = at + 16
        elif size == 0:
            size = to - at
        if size < data - at:
            return
        end = min(to, at + size)
        yield _Part(kind, data, end)
        at = end


def _read_mp4(b: bytes, max_bytes: int, comments: list[str], problems: list[str]) -> None:
    def text(start: int, to: int) -> None:
        if to - start > max_bytes:
            problems.append(f"a tag holds more than the {max_bytes} bytes read")
        elif to > start:
            comments.append(_utf8(b[start:to]))

    for moov in _boxes(b, 0, len(b)):
        if moov.id != "moov":
            continue
        for udta in _boxes(b, moov.data, moov.end):
            if udta.id != "udta":
                continue
            for item in _boxes(b, udta.data, udta.end):
                if item.id == "meta":
                    # a full box: version and flags before its children
                    for ilst in _boxes(b, item.data + 4, item.end):
                        if ilst.id != "ilst":
                            continue
                        for entry in _boxes(b, ilst.data, ilst.end):
                            for data in _boxes(b, entry.data, entry.end):
                                # type indicator 1: UTF-8 text, after 4 bytes of type and 4 of locale
                                if data.id == "data" and data.end - data.data >= 8 and b[data.data + 3] == 1:
                                    text(data.data + 8, data.end)
                elif item.id[0] == "\xa9" and item.end - item.data >= 4:
                    # QuickTime: a 16-bit length and language, then the text
                    length = (b[item.data] << 8) | b[item.data + 1]
                    text(item.data + 4, min(item.end, item.data + 4 + length))
        return
    problems.append("it has no moov box (the index that holds its tags)")


def read_video_comment(b: bytes, kind: str, max_bytes: int) -> tuple[list[str], list[str]]:
    """The text tags of a WebM (every SimpleTag's TagString, attached JSON files) or an MP4 (udta's
    ilst texts and © strings), each up to ``max_bytes``, and the problems met. Never raises."""
    comments: list[str] = []
    problems: list[str] = []
    try:
        if kind == "WebM":
            _read_webm(b, max_bytes, comments, problems)
        else:
            _read_mp4(b, max_bytes, comments, problems)
    except Exception:
        problems.append("its tags could not be read")
    return comments, problems
