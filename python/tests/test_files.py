"""from_file reads the files the app writes (and hostile ones) as the JavaScript core's fromFile
does (python/tests/data/files, written by python/tests/node/fixtures.ts with the core's own
writers, and fromFile's readings of them in expected.json)."""

from __future__ import annotations

import json
import struct
import zlib
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import PYTHON_DIR
from quintic_loops import generate, to_json
from quintic_loops._video_tags import read_video_comment
from quintic_loops.files import from_file
from quintic_loops.params import PARAM_SPECS

FILES = PYTHON_DIR / "tests" / "data" / "files"
EXPECTED = json.loads((FILES / "expected.json").read_text(encoding="utf-8"))
JS_NAME = {s.name: s.js_name for s in PARAM_SPECS}


def as_js(parsed) -> dict:
    return {
        "kind": parsed.kind,
        "from": parsed.source,
        "params": None if parsed.params is None else {JS_NAME[k]: v for k, v in parsed.params.items()},
        "seed": parsed.seed,
        "viaPoints": parsed.via_points,
        "problems": parsed.problems,
        **({"track": parsed.track} if parsed.track is not None else {}),
        **({"retime": parsed.retime} if parsed.retime is not None else {}),
    }


READ = sorted(EXPECTED)


@pytest.mark.parametrize("name", READ)
def test_each_file_reads_as_the_javascript_core_reads_it(name):
    data = (FILES / name).read_bytes()
    assert as_js(from_file(data)) == EXPECTED[name]
    assert as_js(from_file(FILES / name)) == EXPECTED[name]


def test_the_files_cover_every_format_and_refusal():
    kinds = {e["kind"] for e in EXPECTED.values()}
    assert {"SVG", "PNG", "CSV", "JSON", "GIF", "WebM", "MP4", "file"} <= kinds
    problems = [p for e in EXPECTED.values() for p in e["problems"]]
    assert any("wrong CRC" in p for p in problems) and any("entity" in p for p in problems)
    assert any("no Segment" in p for p in problems) and any("no moov box" in p for p in problems)
    assert any("cannot fit" in p for p in problems) and any("track=" in p for p in problems)
    assert sum(1 for e in EXPECTED.values() if "track" in e) >= 3 and sum(1 for e in EXPECTED.values() if "retime" in e) >= 2
    assert {"plain.webm", "plain.mp4", "edited-json.webm", "edited-json.mp4", "track.json", "retimed.json"} <= set(READ)
    assert len(READ) == 44


def test_an_edited_loop_comes_back_whole_from_its_svg_and_png():
    want = (FILES / "edited.json").read_text(encoding="utf-8")
    for name in ("edited.svg", "edited.png", "edited-json.gif", "edited-json.webm", "edited-json.mp4"):
        got = from_file(FILES / name)
        assert got.source == "json" and got.problems == []
        assert to_json(generate(got.params, got.seed, got.via_points)) == want


def png_with(chunks: list[tuple[bytes, bytes]]) -> bytes:
    out = bytes([0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A])
    for kind, data in chunks:
        out += struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return out


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=300), st.sampled_from([b"", b"\x89PNG\r\n\x1a\n", b"GIF89a", b"<svg ", b"# quintic-loops: ", b"{"]))
def test_any_bytes_give_a_sentence_never_an_exception(tail, head):
    got = from_file(head + tail)
    assert (got.params is None) == (got.seed is None)
    assert got.params is not None or len(got.problems) == 1


def test_a_png_chunk_claiming_more_than_the_file_is_refused():
    png = png_with([(b"IHDR", bytes(13))]) + struct.pack(">I", 2**31 - 1) + b"iTXt" + b"quintic-loops\0"
    got = from_file(png)
    assert got.params is None
    assert got.problems == ['this PNG was not made by Quintic Loops (its "iTXt" chunk claims 2147483647 bytes, past the file\'s end)']


def test_a_missing_path_is_a_sentence():
    got = from_file(Path("/nonexistent/loop.svg"))
    assert got.params is None and "cannot be read" in got.problems[0]


def ebml(ident: bytes, content: bytes, size: bytes | None = None) -> bytes:
    """An EBML element with an 8-byte size (or the given size bytes)."""
    return ident + (size if size is not None else bytes([0x01]) + len(content).to_bytes(7, "big")) + content


def webm(tags: list[bytes], *level1: bytes) -> bytes:
    simple = b"".join(ebml(b"\x67\xc8", ebml(b"\x45\xa3", b"TITLE") + ebml(b"\x44\x87", t)) for t in tags)
    body = ebml(b"\x1f\x43\xb6\x75", bytes(300)) + ebml(b"\x12\x54\xc3\x67", ebml(b"\x73\x73", simple)) + b"".join(level1)
    return ebml(b"\x1a\x45\xdf\xa3", ebml(b"\x42\x82", b"webm")) + ebml(b"\x18\x53\x80\x67", body)


def box(kind: bytes, content: bytes) -> bytes:
    return struct.pack(">I", 8 + len(content)) + kind + content


def mp4(udta: bytes) -> bytes:
    return box(b"ftyp", b"isom\0\0\2\0isom") + box(b"moov", box(b"mvhd", bytes(100)) + box(b"udta", udta)) + box(b"mdat", b"\1\2\3")


LINK = b"https://example.org/loops/?seed=video-loop&n=6"


def test_a_webm_link_and_attachment_are_read_with_the_cores_limits():
    got = from_file(webm([b"not ours", LINK]))
    assert (got.kind, got.source, got.seed, got.params["via_point_count"], got.problems) == ("WebM", "link", "video-loop", 6, [])
    want = (FILES / "edited.json").read_bytes()
    attached = ebml(
        b"\x19\x41\xa4\x69",
        ebml(b"\x61\xa7", ebml(b"\x46\x6e", b"quintic-loop.json") + ebml(b"\x46\x60", b"application/json") + ebml(b"\x46\x5c", want)),
    )
    other = ebml(b"\x19\x41\xa4\x69", ebml(b"\x61\xa7", ebml(b"\x46\x60", b"image/png") + ebml(b"\x46\x5c", b"{}")))
    note = b"Quintic loop (its JSON is the attached file quintic-loop.json)"
    file = webm([note], other, attached)
    assert read_video_comment(file, "WebM", 10**6) == ([note.decode(), want.decode()], [])
    assert read_video_comment(file, "WebM", 1000) == ([note.decode()], ["an attached file holds more than the 1000 bytes read"])
    assert read_video_comment(webm([LINK]), "WebM", 10) == ([], ["a tag holds more than the 10 bytes read"])
    got = from_file(file)
    assert got.source == "json" and to_json(generate(got.params, got.seed, got.via_points)) == want.decode()


def test_hostile_webms_give_a_sentence():
    # an unknown-sized Segment and Cluster: the cluster runs to the end, nothing after it is read
    unsized = b"\x01\xff\xff\xff\xff\xff\xff\xff"
    head = ebml(b"\x1a\x45\xdf\xa3", ebml(b"\x42\x82", b"webm"))
    tags = ebml(b"\x12\x54\xc3\x67", ebml(b"\x73\x73", ebml(b"\x67\xc8", ebml(b"\x44\x87", LINK))))
    assert from_file(head + ebml(b"\x18\x53\x80\x67", tags, unsized)).seed == "video-loop"
    cluster_first = head + ebml(b"\x18\x53\x80\x67", ebml(b"\x1f\x43\xb6\x75", bytes(20), unsized) + tags, unsized)
    assert from_file(cluster_first).problems == ["this WebM was not made by Quintic Loops (it carries no share link)"]
    # a TagString claiming 2^56 - 2 bytes is clipped to its parent: no read past the end
    huge = head + ebml(b"\x18\x53\x80\x67", ebml(b"\x12\x54\xc3\x67", ebml(b"\x73\x73", ebml(b"\x67\xc8", ebml(b"\x44\x87", LINK, b"\x01\xff\xff\xff\xff\xff\xff\xfe")))))
    assert read_video_comment(huge, "WebM", 10**6) == ([LINK.decode()], [])
    # an ID of nine bytes (no marker bit in the first byte) ends the walk
    assert from_file(head + b"\x00" * 12).problems == ["this WebM was not made by Quintic Loops (it has no Segment)"]
    # cut anywhere: a sentence or the loop of what is left of the link (sizes are clipped, as the core's)
    for n in range(4, len(huge), 3):
        got = from_file(huge[:n])
        assert got.kind == "WebM" and (got.params is not None or len(got.problems) == 1)


def test_an_mp4_comment_is_read_from_ilst_and_quicktime_strings():
    ilst = box(b"\xa9cmt", box(b"data", b"\0\0\0\1\0\0\0\0" + LINK))
    meta = box(b"meta", bytes(4) + box(b"hdlr", bytes(25)) + box(b"ilst", ilst))
    assert read_video_comment(mp4(meta), "MP4", 10**6) == ([LINK.decode()], [])
    quick = box(b"\xa9cmt", struct.pack(">HH", len(LINK), 0x55C4) + LINK + b"tail")
    assert read_video_comment(mp4(quick), "MP4", 10**6) == ([LINK.decode()], [])
    assert read_video_comment(mp4(quick), "MP4", 5) == ([], ["a tag holds more than the 5 bytes read"])
    got = from_file(mp4(meta))
    assert (got.kind, got.source, got.seed) == ("MP4", "link", "video-loop")
    # a 64-bit size past the end, a size smaller than its header, a size of 0 (to the end)
    big = box(b"ftyp", b"isom") + struct.pack(">I", 1) + b"moov" + struct.pack(">Q", 2**63) + box(b"udta", quick)
    assert from_file(big).seed == "video-loop"
    assert from_file(box(b"ftyp", b"isom") + struct.pack(">I", 3) + b"moov").problems == [
        "this MP4 was not made by Quintic Loops (it has no moov box (the index that holds its tags))"
    ]
    to_end = box(b"ftyp", b"isom") + struct.pack(">I", 0) + b"moov" + box(b"udta", quick)
    assert from_file(to_end).seed == "video-loop"


@settings(max_examples=80, deadline=None)
@given(st.binary(max_size=400), st.sampled_from([bytes([0x1A, 0x45, 0xDF, 0xA3]), b"\0\0\0\x10ftypisom\0\0\0\0"]))
def test_any_video_bytes_give_a_sentence_never_an_exception(tail, head):
    got = from_file(head + tail)
    assert got.kind in ("WebM", "MP4")
    assert got.params is not None or len(got.problems) == 1


def test_track_and_retime_keys_come_back_from_links_and_json():
    from quintic_loops.codec import from_json, parse_query

    q = parse_query("seed=a&n=8&track=20&gap=%2010%20&kmax=0.25&vmax=30")
    assert (q.track, q.retime, q.problems) == ({"width": 20, "gap": 10, "kmax": 0.25}, {"vmax": 30}, [])
    assert parse_query("seed=a&track=").problems == ["track is empty (allowed: 0 < track ≤ 100000); ignored, not a track"]
    assert parse_query("seed=a&track=0").problems == ["track=0 is out of range (allowed: 0 < track ≤ 100000); ignored, not a track"]
    assert parse_query("seed=a&track=1e400").problems == ["track=1e400 is out of range (allowed: 0 < track ≤ 100000); ignored, not a track"]
    assert parse_query("seed=a&gap=3&kmax=1").problems == ["gap, kmax ignored: they apply only to a track of width track, and track is absent"]
    assert parse_query("seed=a&track=5&gap=-1").track == {"width": 5, "gap": 0}
    assert parse_query("seed=a").track is None
    doc = json.loads((FILES / "track.json").read_text(encoding="utf-8"))
    doc["track"] = {"width": 12, "gap": "3", "kmax": None}
    assert from_json(json.dumps(doc)).track == {"width": 12, "gap": 3}
    doc["track"] = None
    assert from_json(json.dumps(doc)).problems == ["track must be an object, got null; ignored"]


TRACK_LINKS = json.loads((PYTHON_DIR / "tests" / "data" / "track-query.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("case", TRACK_LINKS, ids=[c["link"] for c in TRACK_LINKS])
def test_track_keys_read_as_the_javascript_core_reads_them(case):
    from quintic_loops.codec import parse_query

    q = parse_query(case["link"])
    assert {"track": q.track, "retime": q.retime, "problems": q.problems} == {k: case[k] for k in ("track", "retime", "problems")}
