"""The evaluation report of ``evaluate.py``: report.json, report.csv and report.png.

``report.json``::

    {"controllers": {"baseline": {"critical_compliance": c, "critical_first_frequency": Hz,
                                  "rigid": {...}, "nominal": {...}, "per_compliance": [...],
                                  "search": {...}, "floquet": {...} | null,
                                  "critical_compliance_ci95": [lo, hi], "critical_f1": Hz, "seeds": [...], ...},
                     "learned": {...},
                     "ppo": {"critical_compliance": IQM over seeds, "critical_compliance_ci95": [lo, hi],
                             "critical_f1": Hz, "seeds": [...], "runs": [one full result per seed]}},
     "margin_ratio": learned / baseline critical compliance,
     "margin_ratios": {name: critical compliance / the baseline's},
     "settings": {...}, "metadata": {...}}

A controller evaluated once (the baseline, the shipped or a ``--model`` policy, a
``--policy``) keeps the layout it always had, with the protocol's keys added
(:mod:`agents.protocol`); an algorithm evaluated over several training seeds (``--runs``)
has the aggregate keys and its seeds' full results under ``runs``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from bridgewalk_env.io import run_metadata, save_figure, write_json

__all__ = ["write_report", "controller_entries", "CSV_COLUMNS"]

CSV_COLUMNS = ("controller", "compliance", "first_frequency_hz", "episodes", "success_rate", "fall_rate",
               "steps_mean", "distance_mean_m", "peak_deck_acceleration_median", "peak_deck_acceleration_max",
               "comfort_class", "mos_mean_m", "mos_min_m", "mean_abs_action")
_KEYS = ("compliance", "first_frequency", "episodes", "success_rate", "fall_rate", "steps_mean", "distance_mean",
         "peak_deck_acceleration_median", "peak_deck_acceleration_max", "comfort_class", "mos_mean", "mos_min",
         "mean_abs_action")


def metadata(extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Run metadata of a report (:func:`bridgewalk_env.io.run_metadata`) with the versions
    of torch and stable-baselines3."""
    import stable_baselines3
    import torch

    return run_metadata({"torch": torch.__version__, "stable_baselines3": stable_baselines3.__version__,
                         **dict(extra or {})})


def controller_entries(jobs, results, c_range) -> dict[str, dict[str, Any]]:
    """The report's ``controllers`` from the evaluated jobs (in order; :func:`agents.protocol.run_jobs`).

    A name evaluated once keeps its result (with the protocol keys); a name with several
    jobs (the seeds of one algorithm) becomes the aggregate (:func:`agents.protocol.aggregate`)
    with the seeds' results under ``runs``.
    """
    from .protocol import aggregate, shown_source

    grouped: dict[str, list[tuple[Any, dict[str, Any]]]] = {}
    for job, res in zip(jobs, results):
        grouped.setdefault(job.name, []).append((job, res))
    out: dict[str, dict[str, Any]] = {}
    for name, items in grouped.items():
        if len(items) == 1:
            out[name] = items[0][1]
            continue
        runs = [{"seed": job.seed, "source": shown_source(job), **res} for job, res in items]
        entries = [res["seeds"][0] for _, res in items]
        out[name] = {**aggregate(entries, c_range), "algo": name, "runs": runs}
    return out


def _units(name: str, res: Mapping[str, Any]) -> list[tuple[str, Mapping[str, Any]]]:
    """(label, single result) of a controller: itself, or each of its seeds' runs."""
    if "runs" in res:
        return [(f"{name}/seed{r['seed']}", r) for r in res["runs"]]
    return [(name, res)]


def write_report(out: Path, controllers: Mapping[str, dict[str, Any]], settings: Mapping[str, Any],
                 extra_metadata: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Write report.json, report.csv, report.png into ``out`` (atomically); returns the report."""
    from bridgewalk_env.experiments.figures import write_csv

    out = Path(out)
    report: dict[str, Any] = {"controllers": dict(controllers), "settings": dict(settings),
                              "metadata": metadata(extra_metadata)}
    base = controllers.get("baseline", {}).get("critical_compliance")
    learned = controllers.get("learned", {}).get("critical_compliance")
    report["margin_ratio"] = learned / base if base and learned else None
    # a controller that passes the whole grid has a critical compliance beyond c_max: the
    # ratio is then only bounded from below
    lower = controllers.get("learned", {}).get("critical_compliance_lower_bound")
    report["margin_ratio_lower_bound"] = (lower or learned) / base if base and (lower or learned) else None
    report["margin_ratios"] = {name: (res["critical_compliance"] / base if base and res["critical_compliance"]
                                      else None) for name, res in controllers.items() if name != "baseline"}
    rows = []
    for name, res in controllers.items():
        for label, unit in _units(name, res):
            for entry in [unit["rigid"], *unit["per_compliance"]]:
                rows.append([label, *(entry[k] for k in _KEYS)])
    write_csv(out / "report.csv", list(CSV_COLUMNS), rows)
    _plot(out / "report.png", controllers, settings)
    write_json(out / "report.json", report)
    return report


def _plot(path: Path, controllers: Mapping[str, dict[str, Any]], settings: Mapping[str, Any]) -> None:
    from bridgewalk_env.experiments.figures import close, figure

    fig, axes = figure(3, 1, figsize=(7.5, 9.0), sharex=True)
    f_nominal = None
    units = [u for name, res in controllers.items() for u in _units(name, res)]
    for k, (name, res) in enumerate(units):
        pc = res["per_compliance"]
        c = np.array([e["compliance"] for e in pc])
        f_nominal = pc[0]["first_frequency"] * np.sqrt(pc[0]["compliance"])
        crit = res["critical_compliance"]
        low = res.get("critical_compliance_lower_bound")
        label = (f"{name}: critical c = {crit:.3g}" if crit else
                 f"{name}: critical c > {low:.3g} (passes the whole grid)" if low else f"{name}: {res['search']['status']}")
        axes[0].plot(c, [e["success_rate"] for e in pc], "o-", color=f"C{k}", ms=3.5, label=label)
        if crit:
            for ax in axes:
                ax.axvline(crit, color=f"C{k}", ls="--", lw=0.9)
        mos = [e["mos_mean"] if e["mos_mean"] is not None else np.nan for e in pc]
        axes[1].plot(c, mos, "o-", color=f"C{k}", ms=3.5, label=name)
        axes[2].plot(c, [e["peak_deck_acceleration_median"] for e in pc], "o-", color=f"C{k}", ms=3.5, label=name)
    axes[0].axhline(settings.get("threshold", 0.9), color="0.5", lw=0.8, ls=":")
    axes[0].set_ylabel("success rate")
    axes[0].set_ylim(-0.03, 1.03)
    axes[0].set_title(f"Crossings completed, {settings.get('n_episodes')} seeded perturbed episodes per compliance",
                      fontsize=9)
    axes[0].legend(fontsize=8, loc="lower left")
    axes[1].set_ylabel("Hof margin of stability,\nmean at heel strike (m)")
    axes[1].legend(fontsize=8)
    axes[2].set_ylabel("peak midspan deck\nacceleration, median (m/s²)")
    axes[2].set_yscale("log")
    axes[2].set_xlabel("bridge compliance c (log)")
    axes[2].set_xscale("log")
    if f_nominal:
        sec = axes[0].secondary_xaxis("top", functions=(lambda x: f_nominal / np.sqrt(np.maximum(x, 1e-9)),
                                                        lambda f: (f_nominal / np.maximum(f, 1e-9)) ** 2))
        sec.set_xlabel("first bridge frequency f1 (Hz)", fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    close(fig)
