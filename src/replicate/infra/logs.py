"""Run a workflow task with its output in the rule's log file."""

from __future__ import annotations

import contextlib
import sys
import traceback
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def logged(path: str | Path) -> Iterator[None]:
    """Send stdout and stderr to ``path`` for the duration; a failure's traceback goes there too,
    and the exception is raised again so that the rule fails."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with Path(path).open("w", encoding="utf-8") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        try:
            yield
        except BaseException:
            traceback.print_exc(file=fh)
            fh.flush()
            raise
        finally:
            sys.stdout.flush()
