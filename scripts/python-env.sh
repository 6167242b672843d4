#!/usr/bin/env bash
# Makes the Python virtual environment python/.venv (ignored by git) that the Python tests and
# the TypeScript tests reading files with Python's own readers (numpy, PyYAML) use: on first
# use it creates it and installs the package from this tree with its test extras from PyPI;
# later runs reinstall only when python/pyproject.toml changed. `npm test` runs it before
# vitest (pretest), so a clean clone has it before any test needs it.
set -euo pipefail
cd "$(dirname "$0")/.."

venv=python/.venv
python=${PYTHON:-python3}
if [ ! -x "$venv/bin/python" ]; then
  if ! "$python" -m venv "$venv"; then
    echo "python-env: '$python -m venv' failed; on Debian: apt-get install -y python3-venv" >&2
    exit 1
  fi
fi
stamp="$venv/.installed"
if [ ! -f "$stamp" ] || [ python/pyproject.toml -nt "$stamp" ]; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -e "python[test,parquet,dask,pandas]"
  touch "$stamp"
fi
