"""The Python command's --help texts: the JavaScript command's (src/cli/help.ts) sentences for the
flags both have, under the Python program's name."""

from __future__ import annotations

from ._cli_drive import DRIVE_HELP
from ._cli_track import TRACK_HELP
from ._cli_track_files import TRACK_FILES_HELP
from ._jsnum import js_string
from .params import LIMITS, PARAM_SPECS, describe_range

NAME = "quintic-loops"

GENERATE_HELP = f"""{NAME} generate (Python): one loop, on stdout or in a file

Usage: python -m quintic_loops generate --seed S [flags]

  -s, --seed S      the seed: 1 to {LIMITS.max_seed_length} characters (or seed= in --query)
  -f, --format F    json (default: the app's Export JSON, byte for byte), svg (the app's Export
                    SVG), csv (x,y,t,s of the random points), query (the share link's query);
                    the robot formats (Drive) and the track keys (Track) below
  -o, --out FILE    write FILE (whole or not at all) instead of stdout
      --plain       svg: the curve only, without via points and random points
      --even N      csv: N evenly spaced points (by arc length) instead of the random points
      --comment     csv: a first line "# quintic-loops: ?seed=…" with the loop's link
      --from FILE   the loop a file Quintic Loops wrote holds (its JSON, SVG, PNG, WebM, MP4,
                    GIF or a CSV with its link line), instead of the contour flags

Contour (the share link's keys, checked like a link but strictly: a bad value stops the command):
""" + "\n".join(
    f"  --{s.key.ljust(4)} {s.description} ({describe_range(s)}; default {js_string(s.default)})" for s in PARAM_SPECS
) + f"""
  --via  via points set by hand, x,y,vx,vy,ax,ay;… (1 to {LIMITS.max_link_via_points} tuples)
  --query  a share link's query ("seed=misty-heron-42&n=7") or the whole link; flags given
         beside it win (it may carry vmax, alat, along, adec, grip, track, gap, kmax too).
         A negative value is written --x0=-100.

""" + DRIVE_HELP + "\n\n" + TRACK_HELP + "\n" + TRACK_FILES_HELP + """

Exit status: 0 done, 1 failed while writing, 2 bad flags or values (nothing written), 130 interrupted.
"""

MAIN_HELP = f"""{NAME} (Python): random smooth closed curves from quintic via-point splines

Usage:
  python -m quintic_loops generate (--seed S [contour flags] [track flags] | --from FILE) [--format F] [--out FILE]
  python -m quintic_loops generate --help
  python -m quintic_loops --version

For many loops, quintic_loops.dataset.write (Parquet shards, on Dask too).
Exit status: 0 done, 1 failed while writing, 2 bad flags or values (nothing written), 130 interrupted.
"""
