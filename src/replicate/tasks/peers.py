"""Workflow task: this engine and MuJoCo on the same folded chain, error against cost."""

from __future__ import annotations

import math
import resource
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from replicate.infra.provenance import provenance, write_csv, write_json

# the engines are imported by the process that runs them (see :func:`benchmark`)

UNITS = {
    "engine": "",
    "scheme": "",
    "N": "1",
    "dt": "sqrt(L/g)",
    "us_per_step": "us",
    "cost_to_t09_s": "s (wall time to simulate the fall through 0.9 L)",
    "t09_over_freefall": "1",
    "rel_error": "1 (against RATTLE at dt/2 of the finest, the converged discrete chain)",
    "link_error_max": "L",
    "energy_drift": "1 (of the potential energy released)",
    "success": "",
    "message": "",
}
TARGET = {"rel_error": 1e-4, "speedup_min": 50.0, "N": 400}


def _warm():
    """Load this engine's compiled kernels, so that no timed run pays for it."""
    from replicate.chain_scenes import folded_discrete

    for scheme in ("rattle", "moreau"):
        folded_discrete.fall(4, 0.05, 1e-2, scheme)


def _one(job):
    """One run of ``job`` = (kind, N, dt, integrator or scheme, gap): the reference's t09, or a
    row of the table with its cost to t(0.9 L)."""
    from replicate.chain_scenes import folded_discrete, peers

    kind, n, dt, how, gap = job
    if kind == "reference":
        return folded_discrete.fall(n, gap, dt, "rattle").t09_over_freefall
    r = (peers.mujoco_fall if kind == "mujoco" else peers.engine_fall)(n, dt, how, gap)
    t09 = r["t09_over_freefall"]
    r["cost_to_t09_s"] = None if t09 is None else (
        r["us_per_step"] * 1e-6 * math.ceil(t09 * folded_discrete.FREEFALL_09 / dt))
    return r


def _max_rss_mb(who) -> float:
    """The peak resident set (MB) of this process or of its largest child waited for."""
    return resource.getrusage(who).ru_maxrss / 1024.0  # kB on Linux


def _rss_mb() -> float:
    """This process's resident set now (MB); its peak so far where /proc is not there."""
    try:
        pages = int(Path("/proc/self/statm").read_text().split()[1])
    except (OSError, IndexError, ValueError):
        return _max_rss_mb(resource.RUSAGE_SELF)
    return pages * resource.getpagesize() / 2**20


def benchmark(params: dict, out_csv: str | Path, out_json: str | Path) -> dict:
    """Every (engine, scheme, N, dt) of ``params``; for each N, each engine's cheapest run that
    reaches t(0.9 L) to 1e-4, and the speed-up of this engine over MuJoCo at the largest N.
    With ``params["processes"]`` > 1 MuJoCo's runs go that many at a time, one per core (the rule
    holds every core, so no other job shares them), then this engine's one at a time.
    ``peak_rss_mb`` of the result: the resident memory of the processes that ran at once, at their
    peaks (this process's as the workers started), the sum a workflow's per-job limit reads."""
    start = time.perf_counter()
    gap, dts = params["gap"], params["dt_values"]
    jobs = [("reference", n, min(dts) / 2, "rattle", gap) for n in params["n_values"]]
    jobs += [(kind, n, dt, how, gap) for n in params["n_values"] for dt in dts
             for kind, hows in (("mujoco", params["integrators"]), ("replicate", params["schemes"]))
             for how in hows]
    jobs.sort(key=lambda j: -j[1] / j[2])  # the longest first, so that the cores finish together
    processes = params.get("processes", 1)
    done = {}
    # MuJoCo's runs first, one per core, in workers forked from this process before it loads
    # either engine: a worker holds one copy of MuJoCo and of this engine's modules, none of
    # its compiled kernels (the processes together: 364 MB at ci, 420 at publication, 2 cores)
    mujoco_jobs = [j for j in jobs if j[0] == "mujoco"]
    main_mb, workers = _rss_mb(), processes if processes > 1 else 0
    if processes > 1:
        with ProcessPoolExecutor(processes) as pool:
            done.update(zip(mujoco_jobs, pool.map(_one, mujoco_jobs), strict=True))
    # then this engine's (and the untimed references), one at a time in this process with its
    # kernels loaded once: they take seconds, and two processes holding the kernels would
    # pass 500 MB; neither engine is timed beside the other
    _warm()
    done.update((j, _one(j)) for j in jobs if j not in done)
    rss = {"main_before_workers_mb": main_mb, "worker_max_mb": _max_rss_mb(resource.RUSAGE_CHILDREN),
           # the kernel's peak lags its own current count by a page or so (per-thread counters
           # synced late): the peak is at least the resident set read before the workers
           "workers": workers, "main_mb": max(_max_rss_mb(resource.RUSAGE_SELF), main_mb)}
    # the processes that ran at once: this one (as the workers started) and its workers at their
    # peaks, or this one alone at its peak
    rss["peak_rss_mb"] = max(rss["main_before_workers_mb"] + workers * rss["worker_max_mb"], rss["main_mb"])
    rows, cheapest = [], {}
    for n in params["n_values"]:
        ref = done[("reference", n, min(dts) / 2, "rattle", gap)]
        for dt in dts:
            runs = [done[("mujoco", n, dt, i, gap)] for i in params["integrators"]]
            runs += [done[("replicate", n, dt, s, gap)] for s in params["schemes"]]
            for r in runs:
                t09 = r["t09_over_freefall"]
                r["rel_error"] = None if t09 is None else abs(t09 - ref) / ref
                rows.append(r)
                if r["success"] and r["rel_error"] is not None and r["rel_error"] <= TARGET["rel_error"]:
                    key = (n, r["engine"])
                    if key not in cheapest or r["cost_to_t09_s"] < cheapest[key]["cost_to_t09_s"]:
                        cheapest[key] = r
    n_max = max(params["n_values"])
    ours, theirs = cheapest.get((n_max, "replicate")), cheapest.get((n_max, "mujoco"))
    speedup = None if not (ours and theirs) else theirs["cost_to_t09_s"] / ours["cost_to_t09_s"]
    finest = [r for r in rows if r["N"] == n_max and r["dt"] == min(params["dt_values"]) and r["success"]]
    by = {(r["engine"], r["scheme"]): r["t09_over_freefall"] for r in finest}
    agree = None
    if ("mujoco", "RK4") in by and ("replicate", "rattle") in by:
        agree = abs(by[("mujoco", "RK4")] - by[("replicate", "rattle")]) / by[("replicate", "rattle")]
    data = {
        "target": TARGET,
        "mujoco_rk4_vs_rattle_rel_diff": agree,
        "N": n_max,
        "cheapest": {f"{e}_N{n}": {k: r[k] for k in ("scheme", "dt", "rel_error", "cost_to_t09_s")}
                     for (n, e), r in sorted(cheapest.items())},
        "speedup_at_largest_N": speedup,
        # the target is set at N = 400; a smaller largest N does not measure it
        "meets_target": None if n_max < 400 else (speedup is not None and speedup >= TARGET["speedup_min"]),
        # the job's memory (resident set, MB), summed over the processes that ran at once
        "peak_rss_mb": rss["peak_rss_mb"],
        "rss_mb": rss,
    }
    prov = provenance(params, time.perf_counter() - start)
    write_csv(out_csv, {k: [r.get(k) for r in rows] for k in UNITS}, UNITS, prov)
    write_json(out_json, data, prov)
    return data
