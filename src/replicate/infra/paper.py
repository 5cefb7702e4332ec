"""Read the paper's LaTeX: its displayed equations (label, number, section, source line) and the
inline formulas that the audit's prose records check.

The numbering follows the paper's document class: main-text equations are numbered 1, 2, ...
and, after ``\\appendix``, each appendix restarts with its letter (A1, B1, ...).

The project carries an *extract* of the paper (``paper/``): its preamble macros, its section
structure, every displayed equation and, as ``\\prose{label}{formula}``, the inline formulas the
audit checks.  :func:`extract` makes it from the full source; :func:`load_paper` reads either.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

HEADER = """\
% Extract of the LaTeX source of
%   H. Singh and J. A. Hanna, "Pick-up and impact of flexible bodies",
%   J. Mech. Phys. Solids 106, 46-59 (2017); arXiv:1611.03332.
% It holds the preamble's macros, the section structure and every displayed equation with its
% label and environment; the inline formulas that the audit checks are kept as
% \\prose{record label}{formula}.  No prose.  Made from the full source by
%   replicate paper-extract SOURCE OUT
"""

_MATH_ENVS = ("align", "equation", "gather", "multline", "eqnarray")
_ENV_RE = re.compile(
    r"\\begin\{(?P<env>" + "|".join(_MATH_ENVS) + r")(?P<star>\*?)\}(?P<body>.*?)\\end\{(?P=env)(?P=star)\}",
    re.S,
)
_SECTION_RE = re.compile(
    r"\\(?P<kind>section|subsection)(?P<sstar>\*?)\{(?P<title>[^}]*)\}(?:\\label\{(?P<slabel>[^}]*)\})?"
)
_PROSE_RE = re.compile(r"\\prose\{(?P<plabel>[^}]*)\}\{(?P<pbody>(?:[^{}]|\{(?:[^{}]|\{[^{}]*\})*\})*)\}")
_TOKEN_RE = re.compile(
    r"(?P<appendix>\\appendix\b)|" + _SECTION_RE.pattern + "|" + _ENV_RE.pattern + "|" + _PROSE_RE.pattern,
    re.S,
)
_LABEL_RE = re.compile(r"\\label\{([^}]*)\}")
_RELATION_START = re.compile(r"^\s*(=|\\le\b|\\ge\b|<|>)")

# Inline formulas checked by prose records: the text just before the formula in the full source
# (an anchor, so that a typo planted in the formula itself is still found and judged).
PROSE_ANCHORS: dict[str, str] = {
    "prose:invariant_kinetic_energy": "is not invariant under translations, but the quantity ",
    "prose:folded_E_equals_Etilde": "for any arbitrary choice of internal dissipation ",
    "prose:tangent_sum_jump_orthogonal": "thus their sum and jump form an orthogonal pair: ",
    "prose:tangent_sum_jump_norms": "and the identity ",
    "prose:folded_E_reduction": "reduces to ",
    "prose:calkin_march_xdot": "is twice the shock speed, ",
    "prose:folded_norm": "In that problem, ",
    "prose:jump_sigma_zero_P": "reduces to\n",
    "prose:lariat": "would require ",
    "prose:pickup_momentum_continuous_tension": "during pick-up becomes ",
    "prose:steady_catenary_tension": "follows the catenary solution ",
    "prose:pickup_momentum_continuous_tangent": "becomes ",
    "prose:total_energy_bound": "The implication is that ",
    "prose:jump_sigma_nonnegative": "implies ",
    "prose:impact_kinematics_T": "Equation \\eqref{velocity_constraint} requires ",
    "prose:impact_kinematics_sdot": "then gives the shock velocity ",
    "prose:pickup_kinematics_T": "Equation \\eqref{velocity_constraint} requires ",
    "prose:pickup_kinematics_sdot": "then gives the shock velocity ",
    "prose:kink_criterion": "An impact force and associated kink will exist if ",
    "prose:impact_speed_in_kink_criterion": "Because ",
    "prose:catenary_arch_sub_wave_speed": "and ",
    "prose:peel_pickup_velocity": "we know then that ",
    "prose:peel_energy_identity": "We now recognize that ",
    "prose:impact_velocity_minus": "The material velocities in the vicinity of the impact point are ",
    "prose:impact_velocity_plus": " and ",
    "prose:pickup_velocity_minus": "The material velocities in the vicinity of the pick-up point are ",
    "prose:pickup_velocity_plus": " and ",
    "prose:folded_falling_velocity": "indicates that on the falling side, ",
    "prose:folded_falling_acceleration": "and thus ",
    "prose:folded_projected_bulk": "Integrating the projected bulk equation ",
    "prose:peel_force_association": "the association",
    # formulas a check would otherwise build for itself: the definitions of the angle theta, the
    # driving traction of the footnote and what it reduces to, the special cases of Rivlin's law
    "prose:impact_angle": "where ",
    "prose:peel_angle": "where ",
    "prose:driving_traction": "to simplify the driving traction from ",
    "prose:driving_traction_reduced": " to just ",
    "prose:rivlin_no_peel_angle": "If the peeling angle ",
    "prose:rivlin_no_adhesion": "if the adhesion energy ",
}
# For anchors that occur more than once: which occurrence (0-based), in document order.
_PROSE_OCCURRENCE = {
    "prose:pickup_kinematics_T": 1,
    "prose:pickup_kinematics_sdot": 1,
}
# Anchors too common to search from the start of the text: search after this landmark.
_PROSE_AFTER = {
    "prose:tangent_sum_jump_norms": "Substituting for",
    "prose:pickup_momentum_continuous_tangent": "if we assume continuity of tangents",
    "prose:jump_sigma_nonnegative": "Note that given",
    "prose:impact_speed_in_kink_criterion": "transverse wave speed",
    "prose:catenary_arch_sub_wave_speed": "for impact, ",
    "prose:jump_sigma_zero_P": "if $\\jump{\\sigma}=0$",
    "prose:impact_velocity_plus": "vicinity of the impact point are",
    "prose:pickup_velocity_plus": "vicinity of the pick-up point are",
    "prose:folded_falling_acceleration": "indicates that on the falling side",
    "prose:impact_angle": "\\label{projection_momentum}",
    "prose:peel_angle": "\\label{kendall_comparison_equation}",
    "prose:driving_traction_reduced": "to simplify the driving traction from",
}


class PaperError(ValueError):
    """The paper's source is missing, or lacks an equation or formula the audit needs."""


@dataclass(frozen=True)
class Equation:
    """One numbered, labelled line of a displayed equation.

    ``latex`` is the line as printed (label, ``&`` and trailing punctuation removed); ``lead`` is
    the first member of the environment's chain when the line starts with a relation (the
    ``&=`` of a multi-line ``align``), else empty.
    """

    label: str
    number: str
    section: str
    latex: str
    lead: str = ""


@dataclass
class Paper:
    """The displayed equations, by label in document order, and the checked inline formulas."""

    equations: list[Equation]
    prose: dict[str, str] = field(default_factory=dict)

    def equation(self, label: str) -> Equation:
        for e in self.equations:
            if e.label == label:
                return e
        raise PaperError(f"the paper has no displayed equation labelled {label!r}")

    def formula(self, label: str) -> str:
        if label not in self.prose:
            raise PaperError(f"the paper has no inline formula for the record {label!r}")
        return self.prose[label]


def _text(tex) -> str:
    if not isinstance(tex, str):
        raise PaperError(f"the LaTeX source must be text (str), got {type(tex).__name__}")
    return tex


def strip_comments(tex: str) -> str:
    """Remove LaTeX comments (an unescaped ``%`` to the end of its line)."""
    tex = _text(tex)
    return re.sub(r"(?<!\\)%[^\n]*", "", tex)


def _clean_line(line: str) -> str:
    line = _LABEL_RE.sub("", line)
    line = line.replace("&", "")
    line = re.sub(r"\\(nonumber|notag)\b", "", line)
    line = re.sub(r"(\\[,;!]\s*)*[.,]?\s*$", "", line.strip())
    return re.sub(r"\s+", " ", line).strip().rstrip(",.").strip()


def _first_member(line: str) -> str:
    """The left-most member of a relation chain: the text before its first top-level relation."""
    depth = 0
    for i, ch in enumerate(line):
        if ch in "{(":
            depth += 1
        elif ch in "})":
            depth -= 1
        elif depth == 0 and (ch in "=<>" or line.startswith(("\\le", "\\ge"), i)):
            return line[:i].strip()
    return line.strip()


def _body(tex: str) -> str:
    return tex.split("\\begin{document}", 1)[-1]


def parse(tex: str) -> Paper:
    """Equations (and, in an extract, ``\\prose`` formulas) of a LaTeX text, in document order."""
    tex = strip_comments(tex)
    equations: list[Equation] = []
    prose: dict[str, str] = {}
    counter, prefix, appendix_index = 0, "", -1
    in_appendix, section = False, ""
    for m in _TOKEN_RE.finditer(_body(tex)):
        if m.group("appendix"):
            in_appendix = True
            continue
        if m.group("kind"):
            if m.group("kind") == "section" and not m.group("sstar"):
                section = m.group("slabel") or m.group("title")
                if in_appendix:
                    appendix_index += 1
                    prefix, counter = chr(ord("A") + appendix_index), 0
            continue
        if m.group("plabel"):
            prose[m.group("plabel")] = m.group("pbody")
            continue
        if m.group("star"):
            continue
        lead = ""
        for raw in re.split(r"\\\\", m.group("body")):
            if not raw.strip():
                continue
            line = _clean_line(raw)
            continued = bool(_RELATION_START.match(line))  # a line of the chain begun above
            if line and not continued:
                lead = _first_member(line)
            if re.search(r"\\(nonumber|notag)\b", raw):
                continue
            counter += 1
            labels = _LABEL_RE.findall(raw)
            if labels:
                equations.append(Equation(labels[0], f"{prefix}{counter}", section, line, lead if continued else ""))
    return Paper(equations, prose)


def displayed_equations(tex: str) -> list[Equation]:
    """All labelled, numbered lines of displayed equations, in document order."""
    return parse(tex).equations


def _inline_math_after(tex: str, start: int) -> tuple[int, str]:
    """The ``$...$`` formula that begins at ``start`` (after optional white space)."""
    i = start
    while i < len(tex) and tex[i] in " \n\t":
        i += 1
    if i >= len(tex) or tex[i] != "$":
        raise PaperError(f"no inline formula at offset {start}: {tex[start:start + 40]!r}")
    j = tex.index("$", i + 1)
    return i, tex[i + 1 : j]


def prose_formulas(tex: str) -> dict[str, str]:
    """The inline formulas of :data:`PROSE_ANCHORS`, as they occur in a full source."""
    return {label: formula for label, (_, formula) in _prose_matches(_body(strip_comments(tex))).items()}


def _prose_matches(body: str) -> dict[str, tuple[int, str]]:
    out = {}
    for label, anchor in PROSE_ANCHORS.items():
        pos = 0
        if label in _PROSE_AFTER:
            pos = body.find(_PROSE_AFTER[label])
            if pos < 0:
                raise PaperError(f"{label}: the text {_PROSE_AFTER[label]!r} is not in the source")
        occurrence = _PROSE_OCCURRENCE.get(label, 0)
        pattern = re.compile(re.escape(anchor) + r"\s*\$")
        m = None
        for _ in range(occurrence + 1):
            m = pattern.search(body, pos)
            if m is None:
                break
            pos = m.start() + len(anchor)
        if m is None:
            raise PaperError(f"{label}: the text {anchor!r} followed by a formula is not in the source")
        start, formula = _inline_math_after(body, m.start() + len(anchor))
        out[label] = (start, formula.strip())
    return out


def is_extract(tex: str) -> bool:
    """Whether ``tex`` is the project's extract (it holds ``\\prose`` formulas)."""
    return "\\prose{" in _text(tex)


def read_source(path: str | Path) -> str:
    """The text of a LaTeX file at ``path``, which must exist and be UTF-8; raises
    :class:`PaperError` naming the path otherwise."""
    if not isinstance(path, (str, Path)):
        raise PaperError(f"the paper's path must be a str or a Path, got {path!r}")
    path = Path(path)
    if not path.is_file():
        raise PaperError(f"paper source not found at {path.resolve()}")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise PaperError(f"paper source {path} is not UTF-8 text: byte {exc.start} ({exc.object[exc.start]:#04x}) "
                         "cannot be decoded; convert the file to UTF-8") from exc


def load_paper(path: str | Path) -> Paper:
    """Read the paper at ``path``: the project's extract or the full LaTeX source."""
    tex = read_source(path)
    paper = parse(tex)
    if not is_extract(tex):
        paper.prose = prose_formulas(tex)
    missing = sorted(set(PROSE_ANCHORS) - set(paper.prose))
    if missing:
        raise PaperError(f"{path}: no inline formula for the records {missing}")
    return paper


def extract(tex: str) -> str:
    """The project's extract of a full source: macros, structure, displayed equations, formulas."""
    pre, _, body = strip_comments(tex).partition("\\begin{document}")
    macros = [ln.strip() for ln in pre.splitlines() if ln.strip().startswith("\\newcommand")]
    matches = _prose_matches(body)  # each formula where it occurs, in the paper's order
    items: list[tuple[int, str]] = []
    for m in re.finditer(r"\\appendix\b|" + _SECTION_RE.pattern + "|" + _ENV_RE.pattern, body, re.S):
        text = m.group(0)
        if m.group("env"):
            lines = [ln.rstrip() for ln in text.splitlines()]
            text = "\n".join(ln for ln in lines if ln.strip())
        items.append((m.start(), text))
    for label, (pos, formula) in matches.items():
        items.append((pos, f"\\prose{{{label}}}{{{formula}}}"))
    items.sort(key=lambda it: it[0])
    out = [HEADER.rstrip(), "", *macros, "\\newcommand{\\prose}[2]{}", "", "\\begin{document}"]
    out += [text for _, text in items]
    out += ["\\end{document}", ""]
    return "\n".join(out)


def check_extract(extract_text: str, full_text: str) -> list[str]:
    """Differences between an extract and the full source it claims to come from (empty if none)."""
    problems = []
    if extract(full_text) != extract_text:
        problems.append("the extract differs from `replicate paper-extract` of the full source")
    for label, formula in parse(extract_text).prose.items():
        if formula not in full_text:
            problems.append(f"{label}: formula {formula!r} does not occur verbatim in the full source")
    return problems
