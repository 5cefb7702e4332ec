import pytest

from replicate.infra.paper import displayed_equations


def test_every_displayed_equation_is_found_and_numbered(equations):
    numbers = [e.number for e in equations]
    main = [n for n in numbers if n.isdigit()]
    assert main == [str(i) for i in range(1, 38)]
    for letter, count in {"A": 3, "B": 7, "C": 6}.items():
        assert [n for n in numbers if n.startswith(letter)] == [f"{letter}{i}" for i in range(1, count + 1)]
    by_label = {e.label: e.number for e in equations}
    assert by_label["momentum_jump_basis"] == "12"
    assert by_label["compatibility_relation"] == "30"
    assert by_label["projection_momentum"] == "37"
    assert by_label["shock_governing_equation"] == "B6"
    assert by_label["kendall_comparison_equation"] == "C4"
    assert len(set(by_label)) == len(equations) == 53


def test_parser_skips_comments_and_unnumbered_lines():
    tex = r"""\begin{document}
    \begin{align}
    a &= b \label{one}\\
    % c &= d \label{commented}\\
    e &= f \nonumber\\
    g &= h \label{two}
    \end{align}
    \begin{equation*} x = y \end{equation*}
    \appendix
    \section{First}\label{first}
    \begin{equation} z = w \label{three} \end{equation}
    \end{document}"""
    eqs = displayed_equations(tex)
    assert [(e.label, e.number, e.section) for e in eqs] == [
        ("one", "1", ""),
        ("two", "2", ""),
        ("three", "A1", "first"),
    ]
    assert eqs[0].latex == "a = b"


def test_extract_is_what_the_full_source_gives(full_source, paper_path):
    from replicate.infra.paper import check_extract

    assert check_extract(paper_path.read_text(), full_source.read_text()) == []


def test_extract_and_full_source_read_the_same(full_source, paper):
    from replicate.infra.paper import load_paper

    full = load_paper(full_source)
    assert full.equations == paper.equations
    assert full.prose == paper.prose


def test_extract_names_the_paper_and_keeps_no_prose(paper_path):
    text = paper_path.read_text()
    assert "Singh and J. A. Hanna" in text
    assert "arXiv:1611.03332" in text
    assert "Picking up" not in text
    assert "surprising" not in text
    assert len(text) < 20000


def test_every_prose_formula_is_found(paper):
    from replicate.infra.paper import PROSE_ANCHORS

    assert set(paper.prose) == set(PROSE_ANCHORS)
    assert paper.formula("prose:steady_catenary_tension").startswith(r"\sigma = \mu T_2^2")


def test_multiline_align_keeps_the_leading_member(paper):
    assert paper.equation("energy_rewritten_2").lead == "0"
    assert paper.equation("kinetic_energy_change_final").lead == r"\Delta\tilde{T}"
    assert paper.equation("momentum_jump").lead == ""


def test_missing_source_and_missing_formula_are_errors(tmp_path):
    from replicate.infra.paper import PaperError, load_paper

    with pytest.raises(PaperError, match="not found"):
        load_paper(tmp_path / "nope.tex")
    bad = tmp_path / "bad.tex"
    bad.write_text("\\begin{document}\\begin{equation}a=b\\label{x}\\end{equation}\\end{document}")
    with pytest.raises(PaperError, match="followed by a formula is not in the source"):
        load_paper(bad)
