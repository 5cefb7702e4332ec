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
from collections.abc import Mapping
from pathlib import Path

import yaml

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
    "heap": "Appendix D. String pulled from a pile",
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


def mutation_tables(study: dict) -> dict[str, str]:
    """The mutation study's kill rate, by operator, and its survivors."""
    ops = study["per_operator"]
    rows = [[_code(op), str(v["n"]), str(v["killed"])] for op, v in ops.items()]
    survivors = [[_code(r["formula"]), _code(r["operator"]), _math(r["mutant"])] for r in study["survivors"]]
    prov = study["provenance"]
    return {
        "audit_mutations_summary.md": (
            f"**{study['n_killed']} of {study['n_mutants']} mutants killed "
            f"({100 * study['kill_rate']:.1f} %)**, over {study['n_formulas']} formulas; "
            f"{study['n_errors']} of the killed mutants were refused as unreadable. "
            f"Wall time {prov['wall_time_s']:.0f} s.\n"
        ),
        "audit_mutations_operators.md": list_table(["operator", "mutants", "killed"], rows, [40, 30, 30]),
        "audit_mutations_survivors.md": (
            list_table(["formula", "operator", "mutant"], survivors, [25, 15, 60]) if survivors
            else "No mutant survived.\n"
        ),
    }


def audit_tables(audit: dict) -> dict[str, str]:
    recs = audit["records"]
    header = [
        "eq.",
        "label",
        "verdict",
        "equation / statement",
        "kind",
        "residual",
        "conditions",
        "derived from",
    ]

    def rows(rs):
        return [
            [
                r["number"] or "prose",
                _code(r["label"]),
                _verdict_badge(r["verdict"]),
                _math(r["latex"]) if r["latex"] else r["statement"],
                r["kind"],
                _code(r["residual"]),
                r["conditions"],
                ", ".join(_code(d) for d in r["derived_from"]),
            ]
            for r in rs
        ]

    widths = [5, 14, 8, 30, 8, 10, 15, 10]
    out = {"audit_table.md": list_table(header, rows(recs), widths)}
    prose = [r for r in recs if r["label"].startswith("prose:")]
    out["audit_prose.md"] = list_table(header, rows(prose), widths)
    short = ["eq.", "label", "verdict", "equation", "conditions"]
    for key in SECTIONS:
        rs = [r for r in recs if r["section"] == key]
        srows = [[r[0], r[1], r[2], r[3], r[6]] for r in rows(rs)]
        out[f"audit_{key}.md"] = (
            list_table(short, srows, [5, 20, 10, 45, 20])
            + "\nResiduals and derivations: the [audit](audit.md).\n"
            if rs
            else "No displayed equations.\n"
        )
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
        ["section", "verdict", "claim of the paper", "paper", "measured here"],
        [
            [c["section"], _verdict_badge(c["verdict"]), c["claim"], c["paper"], c["measured"]]
            for c in status["claims"]
        ],
        [6, 12, 34, 18, 30],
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


def folded_chain_tables(files: Mapping[str, str | Path]) -> dict[str, str]:
    cols, _units, prov = read_csv(files["folded_chain/summary.csv"])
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
    choice = read_json(files["folded_chain/pareto_choice.json"])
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
    bench = read_json(files["benchmarks/folded_chain.json"])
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
    curve, _, _ = read_csv(files["folded_chain/fall_time_vs_f.csv"])
    out["folded_curve.md"] = (
        f"The closed form, evaluated at {len(curve['f'])} values of f, agrees with "
        f"its mpmath evaluation to {max(curve['rel_error_vs_mpmath']):.1e} relative.\n"
    )
    out["folded_provenance.md"] = _provenance_note(prov)
    return out


def peeling_tables(files: Mapping[str, str | Path]) -> dict[str, str]:
    ch = read_json(files["peeling/checks.json"])
    dps = ch["provenance"]["config"]["reference_dps"]
    rows = [
        [
            f"{x['theta']:.3g}",
            "inf (inextensible)" if x["stiffness"] is None else f"{x['stiffness']:g}",
            f"{x['force']:.17g}",
            x["reference"],
            f"{x['rel_error']:.1e}",
        ]
        for x in ch["extremes"]
    ]
    out = {
        "peeling_extremes.md": list_table(
            ["theta (rad)", "E d/Gamma", "F/(b Gamma)", f"mpmath, {dps} digits", "rel. error"], rows
        )
    }
    grow = [
        [f"{x['theta']:.3g}", f"{x['stiffness']:g}", f"{x['gap']:.6e}", f"{x['rel_error']:.1e}"]
        for x in ch["gap_against_mpmath"]
    ]
    out["peeling_gap_check.md"] = list_table(
        ["theta (rad)", "E d/Gamma", "gap", "rel. error vs mpmath"], grow
    )
    ang = ch["angle_as_adhesion_vanishes"]
    der = ch["derivation"]
    out["peeling_limits.md"] = (
        f"- Worst relative error of every force and gap above against mpmath: {ch['max_rel_error']:.1e}.\n"
        f"- Small angle: theta^2 F/(b Gamma) at theta = 1e-8 is {ch['small_angle_coefficient']:.15g} "
        "(the divergence 2 Gamma/theta^2: peeling cannot occur at zero angle).\n"
        f"- theta = pi: F/(b Gamma) = {ch['force_at_pi']:g}.\n"
        "- Gamma -> 0 at a given pull: the angle vanishes like sqrt(2/phi), phi = F/(b Gamma): "
        + "; ".join(
            f"phi = {a['force_over_adhesion']:g}: theta = {a['theta']:.6g} "
            f"(sqrt(2/phi) = {a['sqrt_2_over_phi']:.6g})"
            for a in ang
        )
        + ".\n"
        "- Derived with sympy from `peeling_energy_jump`: sigma+ = "
        f"{_code(der['sigma_plus_inertial'])}; it equals "
        f"mu s0'^2 + Gamma/(d(1 - cos theta)): **{ch['derived_equals_law_with_inertia']}**; its quasi-static "
        f"limit is Rivlin-Kendall: **{ch['quasi_static_equals_rivlin_kendall']}**.\n"
        f"- Kendall's root {_code(der['kendall_root'])} (a = 1 - cos theta) tends, as E d/Gamma -> oo, to "
        f"{_code(der['kendall_inextensible_limit'])}: **{ch['kendall_tends_to_rivlin']}**.\n"
        "- Audit verdicts: " + ", ".join(f"{_code(k)} {v}" for k, v in ch["audit_verdicts"].items()) + ".\n"
    )
    return out


def admissibility_tables(files: Mapping[str, str | Path]) -> dict[str, str]:
    ch = read_json(files["admissibility/checks.json"])
    kin = ch["kinematics"]
    km = ch["kink_map"]
    cat = ch["catenary"]
    low = ch["lowering"]
    rows = [
        [
            k,
            str(v["samples"]),
            f"{v['velocity_compatibility_max']:.1e}",
            f"{v['velocity_constraint_max']:.1e}",
            f"{v['shock_speed_max']:.1e}",
        ]
        for k, v in kin.items()
    ]
    out = {
        "adm_kinematics.md": list_table(
            [
                "kind",
                "random states",
                "velocity_compatibility residual",
                "velocity_constraint residual",
                "shock_speed residual",
            ],
            rows,
        )
    }
    mrows = [
        [
            k,
            str(v["points"]),
            f"{v['admissible_fraction_where_reaction']:.3f}",
            str(v["admissible_points"]),
            str(v["reaction_iff_supersonic"]),
            f"{v['E_two_ways_max_difference']:.1e}",
            _fmt(v["jump_sigma_min_where_admissible"], ".2e"),
        ]
        for k, v in km.items()
    ]
    out["adm_map.md"] = list_table(
        [
            "kind",
            "grid points",
            "admissible fraction where p > 0",
            "admissible points",
            "reaction iff |s0'| > sqrt(sigma_f/mu)",
            "E: energy_measure_final vs compatibility_relation",
            "min [[sigma]] where admissible",
        ],
        mrows,
    )
    ex = "; ".join(
        f"a/h = {e['a_over_h']:g} at {e['speed']:g} sqrt(g h): {'kink' if e['kink'] else 'smooth'}"
        for e in low["examples"]
    )
    out["adm_criterion.md"] = (
        f"- Steady arches solved from the bulk equation: {cat['arches']} (height, flow speed) pairs of "
        f"{cat['heights'] * cat['flow_speeds']} carry a string arch (contact angles "
        f"{cat['contact_angle_range_deg'][0]:.1f} to {cat['contact_angle_range_deg'][1]:.1f} degrees); the "
        f"criterion holds on all of them: **{cat['criterion_holds_everywhere']}** (smallest "
        f"|s0'|/sqrt(sigma-/mu) = {cat['min_ratio']:.6f}). The solutions are catenaries to "
        f"{cat['catenary_error_max']:.1e} and match the closed form of the criterion to "
        f"{cat['closed_form_ratio_rel_error_max']:.1e}, in {cat['wall_time_s']:.2f} s.\n"
        f"- Transient counter-example, quasi-static lowering of a catenary line, at the configured speeds: "
        f"{ex}. At a/h = 1 the criterion needs a lowering speed above "
        f"{low['critical_speed_at_a_over_h_1']:.6f} sqrt(g h) (closed form and geometry agree to "
        f"{low['closed_form_vs_geometry_rel_error_max']:.0e}); over the range computed the critical speed "
        f"stays below {low['max_critical_speed']:.4f} sqrt(g h).\n"
    )
    return out


def _maybe(v, spec: str) -> str:
    return "not measured (too few resolutions)" if v is None else format(v, spec)


def _order(v) -> str:
    return "none measured (local order not stable)" if v is None else f"{v:.2f}"


def chain_tables(files: Mapping[str, str | Path]) -> dict[str, str]:
    s = read_json(files["chain_validation/summary.json"])
    b = read_json(files["benchmarks/chain.json"])
    h, f, en, dr = s["hanging"], s["falling"], s["energy"], s["driven"]
    rows = [
        [
            "hanging chain, mode frequencies vs continuum (j_0,n/2) sqrt(g/L)",
            "N",
            ", ".join(f"mode {k}: {_order(v)}" for k, v in h["order_in_n"].items()),
            ", ".join(f"mode {k}: {v:.1e}" for k, v in h["finest_n_rel_error"].items()),
        ],
        [
            "hanging chain, simulated vs discrete linear frequency",
            "dt",
            ", ".join(f"{k}: {_order(v)}" for k, v in h["order_in_dt"].items()),
            ", ".join(f"{k}: {v:.1e}" for k, v in h["finest_dt_rel_error"].items()),
        ],
        ["falling chain, floor impulse vs mu g^2 t^3/2", "N", _order(f['order_in_n']), "–"],
        [
            "falling chain, floor force / landed weight vs 3",
            "N",
            _order(f['order_in_n_force_ratio']),
            f"ratio {f['force_ratio_finest']:.5f}; extrapolated in N: {_maybe(f['force_ratio_extrapolated'], '.7f')} "
            f"(estimated error {_maybe(f['force_ratio_extrapolation_error'], '.0e')})",
        ],
        ["falling chain, top vs free fall", "dt", _order(f['order_in_dt']), "–"],
        [
            "falling chain, floor impulse vs the exact discrete answer",
            "–",
            "–",
            f"{f['impulse_error_vs_discrete_max']:.1e}",
        ],
        [
            "RATTLE, energy error of a swinging chain",
            "dt",
            _order(en['order_in_dt']),
            f"{en['max_rel_energy_error']:.1e} max, drift {en['drift']:.1e} over {en['steps']} steps",
        ],
        [
            "heap lift, impulse vs mu U^2 t + mu g U t^2/2",
            "N",
            _order(dr['order_in_n']),
            f"{dr['finest_n_rel_error']:.1e}",
        ],
        ["heap lift, impulse vs the exact discrete answer", "dt", _order(dr['order_in_dt']), "–"],
    ]
    out = {
        "chain_orders.md": list_table(
            ["case", "in", "measured order", "error at the finest"], rows, [46, 6, 22, 26]
        )
    }
    pull = dr["pulled"]
    out["chain_notes.md"] = (
        "- Chain pulled along the floor at constant speed: largest tension "
        f"{pull['max_tension']:.1e}, largest "
        f"height above the floor {pull['max_height']:.1e}, speed error {pull['speed_error']:.1e}: it stays "
        "straight with zero tension.\n"
        f"- Worst link-length error over every validation run: {s['worst_length_error']:.1e} L.\n"
        f"- RATTLE run: {en['steps']} steps of dt = {en['dt']:g} with {en['n_links']} links; relative energy "
        f"drift {en['drift']:.1e} (mean of the second half against the first), largest deviation "
        f"{en['max_rel_energy_error']:.1e}, link-length error {en['length_error']:.1e} L.\n"
    )
    brows = [
        [
            str(int(r["n_links"])),
            "yes" if r["floor"] else "no",
            str(int(r["steps"])),
            f"{r['s_per_step'] * 1e6:.3f}",
            f"{r['ns_per_link_step']:.1f}",
        ]
        for r in b["rows"]
    ]
    t = b["targets"]
    out["chain_cost.md"] = list_table(
        ["links N", "floor", "steps", "us per step", "ns per link per step"], brows
    ) + (
        f"\nCost exponent (log-log slope for N >= 100): no floor {b['cost_exponent']['no_floor']:.3f}, floor "
        f"{b['cost_exponent']['floor']:.3f}. Targets: at most "
        f"{t['floor_1000_ns_per_link_step_max']:g} ns per link "
        f"per step at N = 1000 with the floor (measured {b['floor_1000_ns_per_link_step']:.1f}), at most "
        f"{t['floor_10_us_per_step_max']:g} us per step at N = 10 "
        f"(measured {b['floor_10_us_per_step']:.2f}); "
        f"met: **{'yes' if b['meets_targets'] else 'no'}** (machine: {b['provenance']['platform']}).\n"
    )
    return out


def _provenance_note(prov: dict) -> str:
    c = prov.get("config", {})
    return (
        f"Fidelity `{c.get('fidelity', '?')}`; git commit `{prov.get('git_commit', '?')[:12]}`"
        f"{' (with uncommitted changes)' if prov.get('git_dirty') else ''}; numpy "
        f"{prov['versions'].get('numpy')}, scipy {prov['versions'].get('scipy')}, mpmath "
        f"{prov['versions'].get('mpmath')}.\n"
    )


def figure_substitutions(figures: Mapping[str, str | Path]) -> dict[str, str]:
    """From the metadata each figure rule writes beside its figures: the rule and its sources."""
    out = {}
    for key, png in figures.items():
        meta = read_json(Path(png).with_suffix(".json"))
        tag = "fig_" + key.replace("/", "_")
        out[tag + "_rule"] = f"`{meta['rule']}`"
        out[tag + "_inputs"] = ", ".join(f"`{Path(p).name}`" for p in meta["inputs"]) or "the rule's parameters"
    return out


def assemble(src: Path, files: Mapping[str, str | Path], figures: Mapping[str, str | Path], dest: Path) -> list[str]:
    """Copy the book sources to ``dest``, write the generated includes, the substitutions and the
    figures.  ``files`` maps the name of each results file read (``scene/file``) to its path;
    ``figures`` maps ``scene/name`` to each figure."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(src, dest)
    gen = dest / "_generated"
    gen.mkdir()
    pages: dict[str, str] = {}
    pages.update(audit_tables(read_json(files["symbolic/audit.json"])))
    pages.update(mutation_tables(read_json(files["symbolic/mutations.json"])))
    pages.update(status_tables(read_json(files["status/status.json"])))
    pages.update(folded_chain_tables(files))
    pages.update(peeling_tables(files))
    pages.update(admissibility_tables(files))
    pages.update(chain_tables(files))
    for name, text in pages.items():
        (gen / name).write_text(text, encoding="utf-8")
    for key, png in figures.items():
        target = dest / "figures" / f"{key}.png"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(png, target)
    cfg_path = dest / "_config.yml"
    cfg = yaml.safe_load(cfg_path.read_text(encoding="utf-8"))
    cfg["parse"]["myst_enable_extensions"] = [*cfg["parse"]["myst_enable_extensions"], "substitution"]
    cfg["parse"]["myst_substitutions"] = figure_substitutions(figures)
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False), encoding="utf-8")
    return sorted(pages)


def build(src, files: Mapping[str, str | Path], figures: Mapping[str, str | Path], index_html, record_json,
          params: dict) -> Path:
    """Assemble and build the book with warnings as errors; the HTML ends up beside ``index_html``
    and what was generated is recorded in ``record_json``."""
    start = time.perf_counter()
    out = Path(index_html).parent
    with tempfile.TemporaryDirectory(prefix="replicate-book-") as tmp:
        stage = Path(tmp) / "book"
        pages = assemble(Path(src), files, figures, stage)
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
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        sys.stdout.write(proc.stdout[-20000:])
        sys.stderr.write(proc.stderr[-20000:])
        if proc.returncode != 0:
            raise RuntimeError(f"jupyter-book build failed (exit {proc.returncode}); see the log above")
        html = Path(tmp) / "out" / "_build" / "html"
        if out.exists():
            shutil.rmtree(out)
        shutil.copytree(html, out)
    prov = provenance(params, time.perf_counter() - start)
    write_json(record_json, {"pages_generated": pages, "html": str(out)}, prov)
    return out
