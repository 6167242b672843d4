#!/usr/bin/env bash
# Readies this machine for `npm test` (its pretest step): the Debian browsers the browser and
# engine tests drive, Xvfb for WebKit, and ffmpeg's ffprobe for a recorded file's tags. What is
# missing is installed with apt-get when this runs as root; otherwise it stops at once with the
# one command to run, before any test starts. The paths are the tests' own (CHROME_PATH,
# FIREFOX_PATH, WEBKIT_DRIVER, MINIBROWSER_PATH, FFPROBE_PATH),
# so hiding a browser through them shows what a machine without it gets.
set -euo pipefail

need=()
have() { [[ -x "$1" ]]; }
have "${CHROME_PATH:-/usr/bin/chromium}" || need+=(chromium)
have "${FIREFOX_PATH:-/usr/bin/firefox-esr}" || need+=(firefox-esr)
if ! have "${WEBKIT_DRIVER:-/usr/bin/WebKitWebDriver}" ||
  ! have "${MINIBROWSER_PATH:-/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser}"; then
  need+=(webkit2gtk-driver)
fi
have "${XVFB_RUN:-/usr/bin/xvfb-run}" || need+=(xvfb)
# ffprobe reads a recorded lap's tags (tests/browser/recordMetadata.test.ts).
have "${FFPROBE_PATH:-/usr/bin/ffprobe}" || need+=(ffmpeg)

if ((${#need[@]} == 0)); then exit 0; fi

command="apt-get update && apt-get install -y ${need[*]}"
if [[ "${READY_MACHINE_AS:-$(id -u)}" != "0" ]] || ! command -v apt-get >/dev/null; then
  echo "npm test needs ${need[*]} (Debian packages), which this machine lacks. Install them with:" >&2
  echo "  sudo sh -c '$command'" >&2
  echo "or point CHROME_PATH, FIREFOX_PATH, WEBKIT_DRIVER, MINIBROWSER_PATH, FFPROBE_PATH at copies you have." >&2
  exit 1
fi
echo "npm test: installing ${need[*]} with apt-get" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q "${need[@]}"
