"""The command line's exit statuses and its usage error (src/cli/errors.ts): a bad flag, value or
--out is one line on stderr and exit status 2, before anything is written."""

from __future__ import annotations

import json
import re

#: 0: done; 1: failed while working (I/O); 2: bad command line, nothing done; 130: interrupted.
EXIT_OK, EXIT_FAILURE, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


class UsageError(Exception):
    """A bad flag, value or --out: one line, exit status 2, before any work."""


def quote(value: str) -> str:
    """A value as a message quotes it: bare when it is plain, else as a JSON string."""
    if len(value) > 60:
        return json.dumps(value[:60] + "…", ensure_ascii=False)
    return value if re.fullmatch(r"[\w.+-]+", value, re.ASCII) else json.dumps(value, ensure_ascii=False)
