"""from_file: any file the app writes, read back into the loop it came from (src/core/codec's
fromFile.ts, fileMeta.ts, pngText.ts, gifComment.ts and videoTags.ts, with their sentences): a JSON
export, an SVG with its <metadata>, a PNG with its iTXt chunks, a GIF with its comment, a WebM with
its Tags or attached JSON, an MP4 with its udta, a CSV with its ``# quintic-loops:`` link line.

Like the core's, it never raises, never runs or expands anything (an SVG is searched as text,
never parsed as a document; no entity beyond XML's five and numeric references is read; no chunk
is inflated), bounds its work by the file's size, and gives the whole state or nothing.
"""

from __future__ import annotations

import re
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Union

from ._video_tags import read_video_comment
from .codec import _JS_SPACE, MAX_JSON_LENGTH, from_json, link_query, parse_query
from .params import LIMITS

__all__ = ["ParsedFile", "from_file", "META_KEYWORD"]

META_KEYWORD = "quintic-loops"
SVG_LINK = "ql:link"
SVG_JSON = "ql:json"
COMMENT_PREFIX = f"# {META_KEYWORD}: "
MAX_LINK_LENGTH = 256 * 1024
MAX_FILE_BYTES = 512 * 1024 * 1024
MAX_TEXT_BYTES = 3 * MAX_JSON_LENGTH
MAX_TEXT_FILE_BYTES = 128 * 1024 * 1024
PNG_SIGNATURE = bytes([0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A])


@dataclass
class ParsedFile:
    """What a file says: the state to generate (params, seed, via_points) or Nones and the reason;
    ``kind`` is what the file was read as ("JSON", "SVG", "PNG", "CSV", …), ``source`` whether the
    loop came from its "json" or its "link" (None when refused); ``track`` the track's keys
({"width", "gap", "kmax"?}) and ``retime`` the driving limits when the JSON or link holds them."""

    params: Optional[dict[str, float]]
    seed: Optional[str]
    via_points: Optional[list[dict[str, float]]]
    problems: list[str] = field(default_factory=list)
    kind: str = "file"
    source: Optional[str] = None
    track: Optional[dict[str, float]] = None
    retime: Optional[dict[str, Any]] = None


def _units(text: str) -> int:
    """JavaScript's string length (UTF-16 code units)."""
    return len(text.encode("utf-16-le", "surrogatepass")) // 2


def _refused(kind: str, why: str) -> ParsedFile:
    return ParsedFile(None, None, None, [why], kind, None)


def _read_link(link: str, where: str) -> ParsedFile:
    """fileMeta.ts's readLink: a share link read as a loop."""
    if _units(link) > MAX_LINK_LENGTH:
        return _refused("", f"{where} is {_units(link)} characters long, more than the {MAX_LINK_LENGTH} a link can be")
    parsed = parse_query(link_query(link))
    if parsed.seed is None:
        return _refused("", f"{where} has no seed, so it names no loop")
    if parsed.via_points is not None and len(parsed.via_points) > LIMITS.max_link_via_points:
        return _refused("", f"{where} holds more than {LIMITS.max_link_via_points} via points")
    return ParsedFile(parsed.params, parsed.seed, parsed.via_points, list(parsed.problems), track=parsed.track, retime=parsed.retime)


_NAMED = {"amp": "&", "lt": "<", "gt": ">", "quot": '"', "apos": "'"}
_ENTITY = re.compile(r"&([^;&]{0,12});?", re.DOTALL)


def read_xml_text(content: str) -> Union[str, ValueError]:
    """fileMeta.ts's readXmlText: XML text with its five entities and numeric references read;
    a ValueError (returned) for any other entity."""
    bad: list[str] = []

    def one(m: re.Match) -> str:
        whole, name = m.group(0), m.group(1)
        if not whole.endswith(";"):
            if not bad:
                bad.append(whole[:14])
        elif name in _NAMED:
            return _NAMED[name]
        else:
            code = -1
            if re.fullmatch(r"#x[0-9a-fA-F]{1,6}", name):
                code = int(name[2:], 16)
            elif re.fullmatch(r"#[0-9]{1,7}", name):
                code = int(name[1:], 10)
            if 0 <= code <= 0x10FFFF and not (0xD800 <= code <= 0xDFFF):
                return chr(code)
            if not bad:
                bad.append(whole)
        return ""

    text = _ENTITY.sub(one, content)
    if bad:
        from ._jsnum import js_stringify

        return ValueError(f"it uses the entity {js_stringify(bad[0])}, which no export writes")
    return text


def _from_texts(kind: str, json_text: Optional[str], link: Optional[str], problems: list[str]) -> ParsedFile:
    if json_text is not None:
        parsed = from_json(json_text)
        if parsed.params is None:
            return _refused(kind, f"this {kind}'s loop JSON cannot be read: {parsed.problems[0]}")
        return ParsedFile(
            parsed.params, parsed.seed, parsed.via_points, [*problems, *parsed.problems], kind, "json", parsed.track, parsed.retime
        )
    if link is not None:
        read = _read_link(link, f"this {kind}'s share link")
        if read.params is None:
            return _refused(kind, read.problems[0])
        return ParsedFile(read.params, read.seed, read.via_points, [*problems, *read.problems], kind, "link", read.track, read.retime)
    why = f" ({problems[0]})" if problems else ""
    return _refused(kind, f"this {kind} was not made by Quintic Loops{why}")


# -- PNG (pngText.ts's readPNGText) --------------------------------------------------------------
def _u32(b: bytes, at: int) -> int:
    return int.from_bytes(b[at : at + 4], "big")


def _type_name(b: bytes, at: int) -> str:
    return "".join(chr(c) for c in b[at : at + 4])


def read_png_text(png: bytes, keyword: str, max_bytes: int) -> tuple[list[str], list[str]]:
    """The texts of the PNG's uncompressed iTXt chunks with this keyword, and the problems met."""
    from ._jsnum import js_stringify

    texts: list[str] = []
    problems: list[str] = []
    if not png.startswith(PNG_SIGNATURE):
        return texts, ["it is not a PNG (no PNG signature)"]
    key = keyword.encode("utf-8")
    at = 8
    while at + 12 <= len(png):
        length = _u32(png, at)
        kind = _type_name(png, at + 4)
        data = at + 8
        if length > 0x7FFFFFFF or data + length + 4 > len(png):
            problems.append(f"its {js_stringify(kind)} chunk claims {length} bytes, past the file's end")
            break
        end = data + length
        if kind == "iTXt" and length > len(key) and png[data : data + len(key)] == key and png[data + len(key)] == 0:
            where = f"a {keyword} text chunk"
            if zlib.crc32(png[at + 4 : end]) != _u32(png, end):
                problems.append(f"{where} has a wrong CRC (the file was changed or cut)")
            elif png[data + len(key) + 1] != 0:
                problems.append(f"{where} is compressed, which no export writes")
            else:
                p = data + len(key) + 3
                for _ in range(2):
                    if p > end:
                        break
                    nul = png.find(b"\0", p, end)
                    p = end + 1 if nul < 0 else nul + 1
                if p > end:
                    problems.append(f"{where} is malformed (its fields are not terminated)")
                elif end - p > max_bytes:
                    problems.append(f"{where} holds {end - p} bytes, more than the {max_bytes} read")
                else:
                    try:
                        texts.append(png[p:end].decode("utf-8"))
                    except UnicodeDecodeError:
                        problems.append(f"{where} is not UTF-8 text")
        if kind == "IEND":
            break
        at = end + 4
    return texts, problems


def _js_trim_start(text: str) -> str:
    return text.lstrip(_JS_SPACE)


def _from_png(png: bytes) -> ParsedFile:
    texts, problems = read_png_text(png, META_KEYWORD, MAX_TEXT_BYTES)
    json_text = next((t for t in texts if _js_trim_start(t).startswith("{")), None)
    link = next((t for t in texts if not _js_trim_start(t).startswith("{")), None)
    if json_text is None and link is None and not problems:
        return _refused("PNG", f"this PNG was not made by Quintic Loops (it carries no {META_KEYWORD} text)")
    return _from_texts("PNG", json_text, link, problems)


# -- GIF (gifComment.ts's readGIFComments) and comments ----------------------------------------
def _gif_blocks_start(gif: bytes) -> int:
    flags = gif[10]
    return 13 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0)


def _skip_sub_blocks(gif: bytes, at: int) -> tuple[int, int]:
    size = 0
    while at < len(gif):
        n = gif[at]
        if n == 0:
            return at + 1, size
        if at + 1 + n > len(gif):
            break
        size += n
        at += 1 + n
    return -1, size


def read_gif_comments(gif: bytes, max_bytes: int) -> tuple[list[str], list[str]]:
    """The GIF's comment extensions (Latin-1 text), and the problems met walking its blocks."""
    comments: list[str] = []
    problems: list[str] = []
    if len(gif) < 13 or gif[:6] not in (b"GIF89a", b"GIF87a"):
        return comments, ["it is not a GIF (no GIF signature)"]
    at = _gif_blocks_start(gif)
    while at < len(gif):
        kind = gif[at]
        if kind == 0x3B:
            break
        if kind == 0x21 and at + 1 < len(gif):
            nxt, size = _skip_sub_blocks(gif, at + 2)
            if nxt >= 0 and gif[at + 1] == 0xFE:
                if size > max_bytes:
                    problems.append(f"a comment holds {size} bytes, more than the {max_bytes} read")
                else:
                    data = bytearray()
                    p = at + 2
                    while len(data) < size:
                        n = gif[p]
                        data += gif[p + 1 : p + 1 + n]
                        p += 1 + n
                    comments.append(data.decode("latin-1"))
            at = nxt
        elif kind == 0x2C and at + 10 <= len(gif):
            flags = gif[at + 9]
            at = _skip_sub_blocks(gif, at + 10 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0) + 1)[0]
        else:
            problems.append(f"it has an unknown block (0x{kind:x}) at byte {at}")
            break
        if at < 0:
            problems.append("it is cut short (a block runs past its end)")
            break
    return comments, problems


_SEED_IN_LINK = re.compile(r"(^|[?&])seed=")


def _from_comment(kind: str, comments: list[str], problems: list[str]) -> ParsedFile:
    ours = [c for c in (c.strip(_JS_SPACE) for c in comments) if c.startswith("{") or _SEED_IN_LINK.search(c)]
    if not ours and not problems:
        return _refused(kind, f"this {kind} was not made by Quintic Loops (it carries no share link)")
    json_text = next((c for c in ours if c.startswith("{")), None)
    return _from_texts(kind, json_text, (ours[0] if ours else None) if json_text is None else None, problems)


# -- SVG and text ----------------------------------------------------------------------------------
def _svg_element(metadata: str, name: str) -> Union[str, None, ValueError]:
    opening = metadata.find(f"<{name}>")
    if opening < 0:
        return None
    start = opening + len(name) + 2
    close = metadata.find(f"</{name}>", start)
    if close < 0:
        return ValueError(f"its <{name}> is not closed")
    return read_xml_text(metadata[start:close])


def _from_svg(text: str) -> ParsedFile:
    start = text.find("<metadata")
    end = -1 if start < 0 else text.find("</metadata>", start)
    if start < 0 or end < 0:
        return _refused("SVG", "this SVG was not made by Quintic Loops (it has no metadata)")
    metadata = text[start:end]
    json_text = _svg_element(metadata, SVG_JSON)
    link = _svg_element(metadata, SVG_LINK)
    for value in (json_text, link):
        if isinstance(value, ValueError):
            return _refused("SVG", f"this SVG's metadata cannot be read: {value}")
    if json_text is None and link is None:
        return _refused("SVG", "this SVG was not made by Quintic Loops (its metadata holds no loop)")
    return _from_texts("SVG", json_text, link, [])  # type: ignore[arg-type]


_JS_S = "[" + re.escape(_JS_SPACE) + "]"
_SVG_TAG = re.compile(r"<svg(?:" + _JS_S + "|>)")


def _from_text(text: str) -> ParsedFile:
    head = _js_trim_start(text)
    if head.startswith("{"):
        parsed = from_json(text)
        source = None if parsed.params is None else "json"
        return ParsedFile(parsed.params, parsed.seed, parsed.via_points, list(parsed.problems), "JSON", source, parsed.track, parsed.retime)
    if head.startswith(COMMENT_PREFIX):
        nl = head.find("\n")
        if nl < 0:
            nl = len(head)
        elif nl > 0 and head[nl - 1] == "\r":
            nl -= 1
        return _from_texts("CSV", None, head[len(COMMENT_PREFIX) : nl], [])
    if head.startswith("<") and _SVG_TAG.search(head[:65536]):
        return _from_svg(text)
    if re.match(r"[^\n]{0,2000},", head):
        return _refused(
            "CSV",
            "this CSV was not made by Quintic Loops or carries no link (its first line is no “# quintic-loops:” comment)",
        )
    return _refused("file", "this file is not one Quintic Loops writes (JSON, SVG, PNG, GIF, WebM, MP4 or a CSV with its link)")


def _binary_kind(b: bytes) -> Optional[str]:
    if b.startswith(PNG_SIGNATURE):
        return "PNG"
    if b.startswith(b"GIF8"):
        return "GIF"
    if b.startswith(bytes([0x1A, 0x45, 0xDF, 0xA3])):
        return "WebM"
    if len(b) >= 8 and b[4:8] == b"ftyp":
        return "MP4"
    return None


def from_file(file: Union[bytes, bytearray, memoryview, str, Path, Any]) -> ParsedFile:
    """The loop a file the app wrote carries: its bytes, its text (a str), or a path
    (``pathlib.Path``; a str is the file's text, as the core's fromFile takes it). Never raises."""
    try:
        if isinstance(file, Path):
            try:
                size = file.stat().st_size
            except OSError as e:
                return _refused("file", f"the file {str(file)!r} cannot be read: {e.strerror or e}")
            if size > MAX_FILE_BYTES:
                return _refused("file", f"the file is {size} bytes, more than the {MAX_FILE_BYTES} read")
            file = file.read_bytes()
        if isinstance(file, str):
            return _from_text(file)
        if not isinstance(file, (bytes, bytearray, memoryview)):
            return _refused("file", "from_file expects the file's bytes, its text (a str) or a pathlib.Path")
        b = bytes(file)
        if len(b) > MAX_FILE_BYTES:
            return _refused("file", f"the file is {len(b)} bytes, more than the {MAX_FILE_BYTES} read")
        kind = _binary_kind(b)
        if kind == "PNG":
            return _from_png(b)
        if kind == "GIF":
            comments, problems = read_gif_comments(b, MAX_TEXT_BYTES)
            return _from_comment("GIF", comments, problems)
        if kind is not None:  # WebM or MP4
            comments, problems = read_video_comment(b, kind, MAX_TEXT_BYTES)
            return _from_comment(kind, comments, problems)
        if len(b) > MAX_TEXT_FILE_BYTES:
            return _refused("file", f"the file is {len(b)} bytes, more than the {MAX_TEXT_FILE_BYTES} read as text")
        text = b.decode("utf-8", "replace")
        if text.startswith("\ufeff"):
            text = text[1:]  # TextDecoder drops a byte order mark
        return _from_text(text)
    except Exception:  # not expected; still never an exception for the caller
        return _refused("file", "the file could not be read")
