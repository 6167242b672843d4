#!/usr/bin/env bash
# The Python package's tests (python/, issue 19), run by `npm test` after vitest. On first use it
# makes a virtual environment in python/.venv (ignored by git), installs the package from this
# tree with its test extras from PyPI, then runs pytest; later runs reinstall only when
# python/pyproject.toml changed. The cross-language tests run Node (npx tsx) from the repository.
# Extra arguments go to pytest (bash scripts/python-tests.sh -k golden).
set -euo pipefail
cd "$(dirname "$0")/.."

venv=python/.venv
python=${PYTHON:-python3}
if [ ! -x "$venv/bin/python" ]; then
  if ! "$python" -m venv "$venv"; then
    echo "python-tests: '$python -m venv' failed; on Debian: apt-get install -y python3-venv" >&2
    exit 1
  fi
fi
stamp="$venv/.installed"
if [ ! -f "$stamp" ] || [ python/pyproject.toml -nt "$stamp" ]; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -e "python[test,parquet,dask,pandas]"
  touch "$stamp"
fi
cd python
exec .venv/bin/python -m pytest -q -p no:cacheprovider "$@"
