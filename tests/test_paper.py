from replicate.paper import displayed_equations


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
