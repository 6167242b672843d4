// --help for the program and each command, with examples.

import { fileURLToPath } from "node:url";
import { LIMITS, PARAM_SPECS, describeRange } from "../core/index.ts";
import { BATCH_FORMATS, GENERATE_FORMATS } from "./formats.ts";
import { FILE_FORMATS } from "./trackFormats.ts";

/**
 * Where the format's description is: docs/format.md, shipped in the package two folders above
 * this module (lib/cli/help.js when built, src/cli/help.ts in the repository).
 */
const FORMAT_DOC_PATH = "../../docs/format.md"; // a variable: Vite would inline a literal as an asset
export const FORMAT_DOC = fileURLToPath(new URL(FORMAT_DOC_PATH, import.meta.url));

const FORMAT_LINE = `The parameters, links, random draws and files are described in docs/format.md:
  ${FORMAT_DOC}`;

const PARAMS = PARAM_SPECS.map(
  (s) => `  --${s.key.padEnd(4)} ${s.description} (${describeRange(s)}; default ${s.default})`,
).join("\n");

const CONTOUR = `Contour (the share link's keys, checked like a link but strictly: a bad value stops the command):
${PARAMS}
  --via  via points set by hand, x,y,vx,vy,ax,ay;… (1 to ${LIMITS.maxLinkViaPoints} tuples; docs/format.md's via key)
  --query  a share link's query ("seed=misty-heron-42&n=7") or the whole link; flags given
         beside it win (it may carry vmax, alat, along, adec, grip, track, gap, kmax too).
         A negative value is written --x0=-100.`;

const DRIVE = `Drive (docs/format.md's Retiming; retimed-csv, retimed-json and tum-raceline need --vmax):
  --vmax V --alat A --along A --adec A --grip box|ellipse   the limits of a retimed lap
    (json, svg, csv and query carry them too: the link's keys and the JSON's retime object)
  --format ${FILE_FORMATS.slice(0, 6).join("|")}
  --rows N (default 1000), --by time|length, --duration D (s), --scale S (m per unit),
  --height H and --yaw zero|tangent (crazyflie-csv)`;

const TRACK = `Track (docs/tracks.md; the format's keys: every loop a track drawn by the track rule, n from 3 to 100):
  --track W   the track's width (0 < W ≤ 100000); with it the loop is a track
  --gap G     least clearance between facing stretches (0 ≤ G ≤ 100000; default 0)
  --kmax K    a cap on the centre line's curvature (0 < K ≤ 1000000; default none)
  W + G must be less than the bounds' smaller side. A seed with no valid track in 1000 attempts
  exits 2 with the reason and writes nothing.
  Files (--format): tum-csv (TUMFTM / f1tenth centre line, --scale m per unit, --ds step in m),
  ros-map (NAME.png and NAME.yaml from --out NAME, for nav2_map_server and f1tenth_gym;
  --scale, --resolution m/pixel, --border m), track-svg (both edges in mm: --units-per-mm U,
  default 1; --size A4|A3|A5|Letter|Legal, --landscape, --fit); json adds the "track" object.`;

export const MAIN_HELP = `quintic-loops: random smooth closed curves from quintic via-point splines

Usage:
  quintic-loops generate (--seed S [contour flags] [track flags] | --from FILE) [--format F] [--out FILE]
  quintic-loops batch (--count N [--seed-prefix P] | --seeds A,B,C) --out PATH [contour flags]
                      [track flags] [--format F] [--jobs K]
  quintic-loops <command> --help
  quintic-loops --version

Formats: generate ${GENERATE_FORMATS.join(", ")}; batch ${BATCH_FORMATS.join(", ")}; both
  ${FILE_FORMATS.slice(0, 6).join(", ")},
  ${FILE_FORMATS.slice(6).join(", ")}.

Exit status: 0 done, 1 failed while writing, 2 bad flags or values (nothing written), 130 interrupted.

${FORMAT_LINE}
`;

export const GENERATE_HELP = `quintic-loops generate: one loop, on stdout or in a file

Usage: quintic-loops generate --seed S [flags]

  -s, --seed S      the seed: 1 to ${LIMITS.maxSeedLength} characters (or seed= in --query)
  -f, --format F    json (default: the app's Export JSON, byte for byte), svg (the app's Export
                    SVG), csv (x,y,t,s of the random points), query (the share link's query);
                    the robot formats (Drive) and the track files (Track) below
  -o, --out FILE    write FILE (whole or not at all) instead of stdout
      --plain       svg: the curve only, without via points and random points
      --even N      csv: N evenly spaced points (by arc length) instead of the random points
      --comment     csv: a first line "# quintic-loops: ?seed=…" with the loop's share link
      --from FILE   the loop a file Quintic Loops wrote holds (its JSON, SVG, PNG, WebM, MP4,
                    GIF or a CSV with its link line), instead of the contour flags

${CONTOUR}

${DRIVE}

${TRACK}

Examples:
  quintic-loops generate --seed misty-heron-42 --n 7 --T 12.5 > loop.json
  quintic-loops generate --query "https://example.org/loops/?seed=misty-heron-42&n=7" --format svg -o loop.svg
  quintic-loops generate --seed track --x0=-500 --x1 500 --format csv --even 1000
  quintic-loops generate --seed s --via "0,0,100,0,0,20;300,200,-50,80,0,0" --format query
  quintic-loops generate --from quintic-loop-misty-heron-42.png --format json > loop.json
  quintic-loops generate --seed misty-heron-42 --track 20 --gap 10 --format tum-csv --scale 0.1 -o centre.csv
  quintic-loops generate --seed misty-heron-42 --track 20 --gap 10 --format ros-map --scale 0.1 -o map

${FORMAT_LINE}
`;

export const BATCH_HELP = `quintic-loops batch: N reproducible loops, seeds P-0 … P-(N-1), in parallel

Usage: quintic-loops batch (--count N | --seeds A,B,C) --out PATH [flags]

  -c, --count N        how many loops (1 to 100000000)
  -p, --seed-prefix P  seeds are P-0, P-1, …, P-(N-1) (default "loop")
      --start K        the first seed's index: seeds P-K … P-(K+N-1) (default 0), so that a
                       job array (Slurm, Kubernetes indexed jobs, GNU parallel) splits one batch
  -f, --format F       jsonl (default: one JSON document a line, as the app's Export JSON),
                       csv (seed,x,y,t,s: the random points of every loop), svg-dir (a folder
                       of P-i.svg files), plot-sheet (up to 400 loops on one A4 landscape
                       plotter page, a layer each named by its seed)
  -o, --out PATH       the file (jsonl, csv) or new folder (svg-dir); "-" for stdout (jsonl, csv).
                       Written to a temporary name and renamed when done: never half a file
  -j, --jobs K         worker threads (default: this machine's cores)
  -q, --quiet          no summary line
      --plain          svg-dir: the curve only
      --labels         plot-sheet: each cell's seed below it, in a single-stroke font
      --label-height MM  plot-sheet: the labels' cap height (default 2.5)
      --margin MM      plot-sheet: the page's margin (default 10)
      --gutter MM      plot-sheet: the space between cells (default 5)
      --even N         csv: N evenly spaced points a loop instead of the random points
      --seeds A,B,C    these seeds (1 to 100000, none twice) instead of --count and --seed-prefix
      --skip-invalid   with --track: leave out seeds with no valid track (and say how many)
                       instead of failing the whole batch
  The robot and track formats write one file a loop (ros-map: two) into the new folder --out,
  named by the seed, with generate's flags for the format (--vmax, --scale, --ds, …):
  ${FILE_FORMATS.slice(0, 5).join(", ")},
  ${FILE_FORMATS.slice(5).join(", ")}.

${CONTOUR.replace(/\n {2}--query[\s\S]*$/, "\n  --query  a share link's query without seed (the seeds are P-i); flags beside it win.")}

${TRACK}

Progress (done/total, rate, ETA) is shown on stderr when it is a terminal; a summary line ends it.

Examples:
  quintic-loops batch --count 10000 --seed-prefix track --out tracks.jsonl
  quintic-loops batch -c 500 -p train --n 9 --T 4 --format csv --even 200 -o points.csv
  quintic-loops batch -c 100 --format svg-dir --plain -o loops/ --jobs 2
  quintic-loops batch -c 1000 -p track --track 20 --gap 10 --skip-invalid -o tracks.jsonl
  quintic-loops batch --seeds a,b,c --track 20 --format ros-map --scale 0.1 -o maps/

${FORMAT_LINE}
`;
