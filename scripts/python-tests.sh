#!/usr/bin/env bash
# The Python package's tests (python/, issue 19), run by `npm test` after vitest: readies
# python/.venv (scripts/python-env.sh), then runs pytest. The cross-language tests run Node
# (npx tsx) from the repository.
# Extra arguments go to pytest (bash scripts/python-tests.sh -k golden).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/python-env.sh
cd python
exec .venv/bin/python -m pytest -q -p no:cacheprovider "$@"
