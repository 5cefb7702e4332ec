"""Command line of the tasks a user runs outside the workflow: ``replicate <task> ...``.

``paper-extract`` makes the project's extract of the paper from its full LaTeX source; ``check``
is the CI gate on the results of a run.  The workflow's own tasks are its rules' scripts
(``workflow/scripts/``), each calling one library function.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="replicate", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="task", required=True)

    extract_parser = sub.add_parser("paper-extract", help="the project's extract of the paper's full LaTeX source")
    extract_parser.add_argument("source")
    extract_parser.add_argument("out")

    p = sub.add_parser("check", help="exit 1 if a headline drifted, a claim fell below its verdict or a file read "
                       "is stale or missing; 2 if a file cannot be read or the results are of draft fidelity")
    p.add_argument("--status", required=True, help="the status page's data (status/status.json of a run)")
    p.add_argument("--expected", required=True, help="config/expected_results.yaml")
    p.add_argument("--results", required=True, help="the results folder the headlines are read from")
    p.add_argument("--claims", help="config/claims.yaml (default: claims.yaml beside --expected)")

    a = ap.parse_args(argv)
    if a.task == "paper-extract":
        from replicate.infra.paper import PaperError, extract, read_source

        try:
            text = extract(read_source(a.source))
        except PaperError as exc:
            extract_parser.error(f"source: {exc}")  # usage and the message on stderr, exit status 2
        try:
            Path(a.out).write_text(text, encoding="utf-8")
        except OSError as exc:
            extract_parser.error(f"out: cannot write {a.out}: {exc.strerror}")
        print(a.out)
        return 0
    from replicate.reporting.status import check

    return check(a.status, a.expected, a.results, a.claims)


if __name__ == "__main__":
    sys.exit(main())
