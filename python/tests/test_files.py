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
    }


# WebM and MP4 tags are not read by the Python package yet (test_a_video_says_so).
READ = sorted(n for n in EXPECTED if EXPECTED[n]["kind"] not in ("WebM", "MP4"))


@pytest.mark.parametrize("name", READ)
def test_each_file_reads_as_the_javascript_core_reads_it(name):
    data = (FILES / name).read_bytes()
    assert as_js(from_file(data)) == EXPECTED[name]
    assert as_js(from_file(FILES / name)) == EXPECTED[name]


def test_the_files_cover_every_format_and_refusal():
    kinds = {e["kind"] for e in EXPECTED.values()}
    assert {"SVG", "PNG", "CSV", "JSON", "GIF", "file"} <= kinds
    problems = [p for e in EXPECTED.values() for p in e["problems"]]
    assert any("wrong CRC" in p for p in problems) and any("entity" in p for p in problems)
    assert len(READ) == 24


def test_an_edited_loop_comes_back_whole_from_its_svg_and_png():
    want = (FILES / "edited.json").read_text(encoding="utf-8")
    for name in ("edited.svg", "edited.png", "edited-json.gif"):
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


def test_a_video_says_it_is_not_read_here_yet():
    webm = bytes([0x1A, 0x45, 0xDF, 0xA3]) + bytes(40)
    got = from_file(webm)
    assert got.params is None and got.kind == "WebM"
    assert got.problems == ["this WebM's tags are not read by the Python package yet: use the CLI's `generate --from FILE`"]
    assert from_file(b"\0\0\0\x18ftypisom" + bytes(16)).kind == "MP4"
