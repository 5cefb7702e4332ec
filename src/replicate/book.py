"""Assemble the jupyter-book from ``book/`` and the results, then build it offline.

Chapters are written by hand in ``book/`` and pull every number, table and figure from
``_generated/`` includes made here from the results files; nothing is recomputed.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .plots.folded_chain import FIGURES as FOLDED_FIGURES
from .provenance import provenance, read_csv, read_json, write_json

SECTIONS = {
    "governing": "II. Geometry and governing equations",
    "invariance": "III. Translational invariance and energy dissipation",
    "compatibility": "IV. A compatibility relation between the supplies",
    "conserving": "V. Shocks conserving translation-invariant energy",
    "admissibility": "VI. Admissibility of a kink during pick-up and impact",
    "clausius_duhem": "Appendix A. The Clausius-Duhem inequality",
    "falling": "Appendix B. Falling folded chain",
    "peel": "Appendix C. Peeling",
}


def _cell(text) -> str:
    """One list-table cell: text on one line, never empty."""
    s = " ".join(str(text).split())
    return s if s else "–"


def _math(latex: str) -> str:
    latex = " ".join(latex.split())
    return f"{{math}}`{latex}`" if latex else "–"


def _code(text: str) -> str:
    text = " ".join(str(text).split()).replace("`", "'")
    return f"``{text}``" if text else "–"


def list_table(
    header: list[str], rows: list[list[str]], widths: list[int] | None = None, name: str = ""
) -> str:
    out = [":::{list-table}" + (f" {name}" if name else ""), ":header-rows: 1"]
    if widths:
        out.append(":widths: " + " ".join(map(str, widths)))
    out.append("")
    for row in [header, *rows]:
        out.append("* - " + _cell(row[0]))
        out += ["  - " + _cell(c) for c in row[1:]]
    out.append(":::")
    return "\n".join(out) + "\n"


def _verdict_badge(v: str) -> str:
    return {
        "holds": "**holds**",
        "holds-if": "**holds-if**",
        "fails": "**FAILS**",
        "definition": "definition",
        "reproduced": "**reproduced**",
        "partly": "**partly**",
        "not reproduced": "*not reproduced*",
    }.get(v, v)


def audit_tables(audit: dict) -> dict[str, str]:
    recs = audit["records"]
    header = [
        "eq.",
        "label",
        "equation / statement",
        "kind",
        "verdict",
        "residual",
        "conditions",
        "derived from",
    ]

    def rows(rs):
        return [
            [
                r["number"] or "prose",
                _code(r["label"]),
                _math(r["latex"]) if r["latex"] else r["statement"],
                r["kind"],
                _verdict_badge(r["verdict"]),
                _code(r["residual"]),
                r["conditions"],
                ", ".join(_code(d) for d in r["derived_from"]),
            ]
            for r in rs
        ]

    widths = [5, 14, 30, 8, 8, 10, 15, 10]
    out = {"audit_table.md": list_table(header, rows(recs), widths)}
    prose = [r for r in recs if r["label"].startswith("prose:")]
    out["audit_prose.md"] = list_table(header, rows(prose), widths)
    for key in SECTIONS:
        rs = [r for r in recs if r["section"] == key]
        out[f"audit_{key}.md"] = list_table(header, rows(rs), widths) if rs else "No displayed equations.\n"
    s = audit["summary"]
    prov = audit["provenance"]
    v = s["verdicts"]
    out["audit_summary.md"] = (
        f"The audit covers **{s['equations_covered']} of the paper's {s['n_equations']} labelled "
        f"displayed equations** and **{s['n_prose']} relations stated in prose**, "
        f"{s['n_records']} records in all: "
        + ", ".join(f"{k}: {n}" for k, n in sorted(v.items()))
        + f". It ran in {prov['wall_time_s']:.1f} s (sympy {prov['versions']['sympy']}).\n\n"
        + (
            "Relations that do not hold as printed: "
            + ", ".join(_code(x) for x in s["fails"])
            + ". Their rows below give the residual and "
            "the conditions under which they hold.\n"
            if s["fails"]
            else ""
        )
    )
    fails = [r for r in recs if r["verdict"] == "fails"]
    out["audit_fails.md"] = (
        list_table(
            ["label", "statement", "residual", "holds when"],
            [[_code(r["label"]), r["statement"], _code(r["residual"]), r["conditions"]] for r in fails],
            [20, 35, 20, 25],
        )
        if fails
        else "Every relation holds as printed.\n"
    )
    return out


def status_tables(status: dict) -> dict[str, str]:
    claims = list_table(
        ["section", "claim of the paper", "paper", "measured here", "verdict"],
        [
            [c["section"], c["claim"], c["paper"], c["measured"], _verdict_badge(c["verdict"])]
            for c in status["claims"]
        ],
        [6, 34, 18, 30, 12],
    )
    heads = list_table(
        ["headline", "value", "expected", "tolerance", "ok"],
        [
            [
                _code(h["id"]),
                _code(repr(h["value"])),
                _code(repr(h["expected"])),
                _code(str(h["tolerance"] or "exact")),
                "yes" if h["ok"] else "**NO**",
            ]
            for h in status["headlines"]
        ],
        [25, 25, 25, 15, 10],
    )
    n = {
        v: sum(c["verdict"] == v for c in status["claims"])
        for v in ("reproduced", "partly", "not reproduced")
    }
    summary = (
        f"Of {len(status['claims'])} claims: "
        + ", ".join(f"{k} {v}" for k, v in n.items())
        + f". Headline results within tolerance: {sum(h['ok'] for h in status['headlines'])} "
        f"of {len(status['headlines'])}.\n"
    )
    return {"status_claims.md": claims, "status_headlines.md": heads, "status_summary.md": summary}


def _fmt(x, spec=".3e"):
    if isinstance(x, str) or x is None:
        return x or "–"
    if x != x:  # NaN marks a check that does not apply to this row
        return "n/a"
    return format(x, spec)


def folded_chain_tables(results: Path) -> dict[str, str]:
    d = results / "folded_chain"
    cols, units, prov = read_csv(d / "summary.csv")
    n = len(cols["f"])
    rows = []
    for i in range(n):
        rows.append(
            [
                _fmt(cols["f"][i], "g"),
                _fmt(cols["fall_time"][i], ".12f"),
                str(cols["fall_time_exact"][i]),
                _fmt(cols["fall_time_rel_error"][i], ".1e"),
                _fmt(cols["fall_time_freefall_ratio"][i], ".10f"),
                _fmt(cols["history_error"][i], ".1e"),
                _fmt(cols["ode_fall_time_rel_error"][i], ".1e"),
                _fmt(cols["ode_history_error"][i], ".1e"),
                _fmt(cols["calkin_march_error"][i], ".1e"),
                _fmt(cols["free_fall_error"][i], ".1e"),
                _fmt(cols["energy_residual_max"][i], ".1e"),
                _fmt(cols["energy_budget_residual_max"][i], ".1e"),
                f"{cols['speed_exponent'][i]:.4f} ({cols['speed_exponent_exact'][i]:g})",
                f"{cols['wall_time_s'][i] * 1e3:.2f}",
                str(int(cols["n_output"][i])),
            ]
        )
    out = {
        "folded_summary.md": list_table(
            [
                "f",
                "fall time / sqrt(l/g)",
                "exact (mpmath)",
                "rel. error",
                "/ free fall",
                "history error",
                "ODE fall-time error",
                "ODE history error",
                "Calkin-March error",
                "free-fall error",
                "energy residual",
                "budget residual",
                "speed exponent (exact)",
                "wall time (ms)",
                "outputs",
            ],
            rows,
        )
    }
    choice = read_json(d / "pareto_choice.json")
    crow = []
    for name, c in choice["cheapest_route_per_fidelity"].items():
        tol = choice["tolerances"][name]
        if c is None:
            crow.append([name, f"{tol:g}", "none meets it", "–", "–"])
        else:
            crow.append(
                [
                    name,
                    f"{tol:g}",
                    _code(c["route"] + (f" rtol={c['rtol']:g}" if c["rtol"] else "")),
                    f"{c['error']:.1e}",
                    f"{c['wall_time_s'] * 1e3:.2f}",
                ]
            )
    out["folded_choice.md"] = list_table(
        ["fidelity", "tolerance", "cheapest route meeting it", "its worst error", "wall time (ms)"],
        crow,
    ) + (
        f"\nDefault route: {_code(choice['default_route'])}; "
        f"it is the cheapest for every fidelity: **{'yes' if choice['default_is_cheapest'] else 'no'}**.\n"
    )
    bench = read_json(results / "benchmarks" / "folded_chain.json")
    brow = [
        [
            _fmt(x["f"], "g"),
            str(x["n_output"]),
            f"{x['best_s'] * 1e3:.2f}",
            f"{x['median_s'] * 1e3:.2f}",
            f"{x['history_error']:.1e}",
        ]
        for x in bench["figures"]
    ]
    t = bench["target"]
    out["folded_benchmark.md"] = list_table(
        ["f", "outputs", "best (ms)", "median (ms)", "error vs mpmath"], brow
    ) + (
        f"\nTarget: at least {t['min_outputs']} output times at error below {t['max_error']:g} "
        f"in under {t['max_time_s'] * 1e3:g} ms. Met: **{'yes' if bench['meets_target'] else 'no'}** "
        f"(worst median {bench['worst_median_s'] * 1e3:.2f} ms, worst error {bench['worst_error']:.1e}; "
        f"machine: {bench['provenance']['platform']}).\n"
    )
    curve, _, _ = read_csv(d / "fall_time_vs_f.csv")
    out["folded_curve.md"] = (
        f"The closed form, evaluated at {len(curve['f'])} values of f, agrees with "
        f"its mpmath evaluation to {max(curve['rel_error_vs_mpmath']):.1e} relative.\n"
    )
    out["folded_provenance.md"] = _provenance_note(prov)
    return out


def _provenance_note(prov: dict) -> str:
    c = prov.get("config", {})
    return (
        f"Fidelity `{c.get('fidelity', '?')}`; git commit `{prov.get('git_commit', '?')[:12]}`"
        f"{' (with uncommitted changes)' if prov.get('git_dirty') else ''}; numpy "
        f"{prov['versions'].get('numpy')}, scipy {prov['versions'].get('scipy')}, mpmath "
        f"{prov['versions'].get('mpmath')}.\n"
    )


def figure_blocks(figs: dict[str, str], rule: str, subdir: str) -> dict[str, str]:
    out = {}
    for name, caption in figs.items():
        target = f"results/{subdir}/figures/{name}.png"
        out[f"fig_{subdir}_{name}.md"] = (
            f":::{{figure}} /figures/{subdir}/{name}.png\n:name: fig-{subdir}-{name}\n:width: 100%\n\n"
            f"{caption} Made by rule `{rule}`: `snakemake --cores 2 {target}`.\n:::\n"
        )
    return out


def assemble(src: Path, results: Path, dest: Path) -> list[str]:
    """Copy the book sources to ``dest`` and write the generated includes and figures."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(src, dest)
    gen = dest / "_generated"
    gen.mkdir()
    pages: dict[str, str] = {}
    pages.update(audit_tables(read_json(results / "symbolic" / "audit.json")))
    pages.update(status_tables(read_json(results / "status" / "status.json")))
    pages.update(folded_chain_tables(results))
    pages.update(figure_blocks(FOLDED_FIGURES, "folded_chain_figures", "folded_chain"))
    for name, text in pages.items():
        (gen / name).write_text(text, encoding="utf-8")
    figdir = results / "folded_chain" / "figures"
    shutil.copytree(figdir, dest / "figures" / "folded_chain")
    return sorted(pages)


def build(src: str | Path, results: str | Path, out: str | Path, params: dict) -> Path:
    """Assemble and build the book with warnings as errors; the HTML ends up in ``out``."""
    start = time.perf_counter()
    src, results, out = Path(src), Path(results), Path(out)
    with tempfile.TemporaryDirectory(prefix="replicate-book-") as tmp:
        stage = Path(tmp) / "book"
        pages = assemble(src, results, stage)
        cmd = [
            str(Path(sys.executable).with_name("jupyter-book")),
            "build",
            str(stage),
            "--path-output",
            str(Path(tmp) / "out"),
            "--warningiserror",
            "--keep-going",
            "--builder",
            "html",
        ]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        sys.stdout.write(proc.stdout[-20000:])
        sys.stderr.write(proc.stderr[-20000:])
        if proc.returncode != 0:
            raise RuntimeError(f"jupyter-book build failed (exit {proc.returncode}); see the log above")
        html = Path(tmp) / "out" / "_build" / "html"
        if out.exists():
            shutil.rmtree(out)
        shutil.copytree(html, out)
    write_json(
        out.parent / "book.json",
        {"pages_generated": pages, "html": str(out)},
        provenance(params, time.perf_counter() - start),
    )
    return out
