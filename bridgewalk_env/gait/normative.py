"""Normative data of normal adult walking, in the project's conventions.

The files and their sources are in ``bridgewalk_env/gait/data/normative/README.md``:
sagittal joint angles over the gait cycle (Fukuchi, Fukuchi & Duarte 2018, CC BY 4.0),
one foot's vertical ground reaction over stance (Gutenberg Gait Database, Horst et al.
2021), one foot's anterior-posterior (fore-aft) ground reaction over stance (Fukuchi 2018,
treadmill) and gait timing (Fukuchi 2018). Angles are converted to the project's signs (hip
flexion +, **knee extension +**, ankle dorsiflexion +) and stay in degrees; forces are in
body weights.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = ["NormativeGait", "load_normative", "NORMATIVE_DIR"]

#: the folder of the shipped normative data files
NORMATIVE_DIR = Path(__file__).resolve().parent / "data" / "normative"


@dataclass(frozen=True)
class NormativeGait:
    """Normative walking curves (arrays read-only)."""

    cycle_percent: np.ndarray
    """(m,) % of the gait cycle, 0 = heel strike, 100 = the same foot's next heel strike."""
    angle_mean: np.ndarray
    """(m, 3) hip, knee, ankle, degrees, project signs (knee extension +)."""
    angle_sd: np.ndarray
    """(m, 3) between-subject SD, degrees."""
    stance_percent: np.ndarray
    """(k,) % of one foot's stance."""
    force_mean: np.ndarray
    """(k,) vertical ground reaction of one foot, body weights."""
    force_sd: np.ndarray
    """(k,) its between-subject SD, body weights."""
    timing: dict
    """Stance fraction, double support, cadence, speed, step length (``timing.json``'s
    ``primary_set``: each ``{"mean": …, "sd": …}``)."""
    fx_stance_percent: np.ndarray | None = None
    """(k,) % of one foot's stance for the anterior-posterior force."""
    fx_mean: np.ndarray | None = None
    """(k,) anterior-posterior ground reaction of one foot, body weights, + forward (the
    walking direction: braking is negative)."""
    fx_sd: np.ndarray | None = None
    """(k,) its SD between the curves (both legs of each person), body weights."""


def _read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:] if ln.strip()])
    return header, data


@lru_cache(maxsize=1)
def load_normative() -> NormativeGait:
    """The shipped normative data (read once per process)."""
    ha, a = _read_csv(NORMATIVE_DIR / "joint_angles.csv")
    hg, g = _read_csv(NORMATIVE_DIR / "grf_vertical.csv")
    col = {name: i for i, name in enumerate(ha)}
    sign = np.array([1.0, -1.0, 1.0])  # source: knee flexion +; project: knee extension +
    mean = np.column_stack([a[:, col[f"{j}_mean"]] for j in ("hip", "knee", "ankle")]) * sign
    sd = np.column_stack([a[:, col[f"{j}_sd"]] for j in ("hip", "knee", "ankle")])
    gcol = {name: i for i, name in enumerate(hg)}
    timing = json.loads((NORMATIVE_DIR / "timing.json").read_text())["primary_set"]
    hx, x = _read_csv(NORMATIVE_DIR / "grf_ap.csv")
    xcol = {name: i for i, name in enumerate(hx)}
    arrays = [a[:, col["percent"]], mean, sd, g[:, gcol["percent_stance"]], g[:, gcol["fz_mean_bw"]],
              g[:, gcol["fz_sd_bw"]]]
    ap = {"fx_stance_percent": x[:, xcol["percent_stance"]], "fx_mean": x[:, xcol["fx_mean_bw"]],
          "fx_sd": x[:, xcol["fx_sd_bw"]]}
    for arr in (*arrays, *ap.values()):
        arr.setflags(write=False)
    return NormativeGait(*arrays, timing=timing, **ap)
