"""Read the paper's LaTeX source: its displayed equations, their labels and numbers.

The numbering follows the paper's document class: main-text equations are numbered 1, 2, ...
and, after ``\\appendix``, each appendix restarts with its letter (A1, B1, ...).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

_MATH_ENVS = ("align", "equation", "gather", "multline", "eqnarray")
_ENV_RE = re.compile(
    r"\\begin\{(?P<env>" + "|".join(_MATH_ENVS) + r")(?P<star>\*?)\}(?P<body>.*?)\\end\{(?P=env)(?P=star)\}",
    re.S,
)
_TOKEN_RE = re.compile(
    r"\\appendix\b|\\section\*?\{(?P<title>[^}]*)\}(?:\\label\{(?P<slabel>[^}]*)\})?|" + _ENV_RE.pattern,
    re.S,
)
_LABEL_RE = re.compile(r"\\label\{([^}]*)\}")


@dataclass(frozen=True)
class Equation:
    """One numbered, labelled line of a displayed equation."""

    label: str
    number: str
    section: str
    latex: str


def strip_comments(tex: str) -> str:
    """Remove LaTeX comments (an unescaped ``%`` to the end of its line)."""
    return re.sub(r"(?<!\\)%[^\n]*", "", tex)


def _clean_line(line: str) -> str:
    line = _LABEL_RE.sub("", line)
    line = line.replace("&", "")
    line = re.sub(r"\\(nonumber|notag)\b", "", line)
    line = re.sub(r"\\[,;!]\s*[.,]?\s*$", "", line.strip())
    return re.sub(r"\s+", " ", line).strip().rstrip(",.").strip()


def displayed_equations(tex: str) -> list[Equation]:
    """All labelled, numbered lines of displayed equations, in document order."""
    tex = strip_comments(tex)
    tex = tex.split("\\begin{document}", 1)[-1]
    equations: list[Equation] = []
    counter, prefix, appendix_index = 0, "", -1
    in_appendix, section = False, ""
    for m in _TOKEN_RE.finditer(tex):
        token = m.group(0)
        if token.startswith("\\appendix"):
            in_appendix = True
            continue
        if token.startswith("\\section"):
            section = m.group("slabel") or m.group("title")
            if in_appendix:
                appendix_index += 1
                prefix, counter = chr(ord("A") + appendix_index), 0
            continue
        if m.group("star"):
            continue
        for raw in re.split(r"\\\\", m.group("body")):
            if not raw.strip() or re.search(r"\\(nonumber|notag)\b", raw):
                continue
            counter += 1
            labels = _LABEL_RE.findall(raw)
            if labels:
                equations.append(Equation(labels[0], f"{prefix}{counter}", section, _clean_line(raw)))
    return equations


def load_equations(path: str | Path) -> list[Equation]:
    """Parse the paper at ``path``; raise FileNotFoundError with the path if it is missing."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"paper source not found at {path.resolve()}")
    return displayed_equations(path.read_text(encoding="utf-8"))
