"""The walker as the deck sees it: an equivalent mass-spring-damper, from the free decay of
the first mode with the baseline walker near midspan (issue: "interaction with a lively deck").

For each bridge (the shipped truss scaled to f1 = 2.7, 4.5, 5 and 8 Hz): walk the normal
gait on to the deck until the torso is ``--lead`` m before midspan; copy the simulator;
kick mode 1 of the copy (η̇1 += v0, a midspan amplitude of ``--amplitude`` m) and walk both
on for ``--window`` s. The difference of η1 between the kicked and the plain walk is the
free decay of the coupled mode (the walker's own forcing cancels to first order); one
damped sinusoid fitted to it gives the coupled pole, and the poles of all bridges give the
walker's SMD of the body's mass (:mod:`bridgewalk_env.analysis.interaction`). Printed beside
the empty bridge and Shahabpoor, Pavić & Racić (2016): 2.75-3.0 Hz, ζ 27.5-30 %.

    python benchmarks/bench_walker_smd.py [--gait normal] [--amplitude 5e-4] [--json]
                                          [--plan GAIT.json] [--gains TUNE.json]

``--plan`` walks a gait file instead of the shipped plan of ``--gait``, ``--gains`` a gains
tuner's record (its ``gains_full``) instead of the shipped gains (candidates before shipping).
"""

from __future__ import annotations

import argparse
import copy
import json
import math

import numpy as np

from bridgewalk_env.analysis.interaction import coupled_poles, fit_damped_sinusoid, identify_smd
from bridgewalk_env.bridge.compliance import nominal_bridge, scaled
from bridgewalk_env.bridge.response import deck_rows
from bridgewalk_env.control.baseline import load_tuned_gains
from bridgewalk_env.gait.library import load_gait
from bridgewalk_env.sim.simulator import WalkSimulator

F1 = (2.7, 4.5, 5.0, 8.0)
#: Shahabpoor, Pavić & Racić (2016): walking people as a SMD, mid-range values
PEOPLE_F, PEOPLE_ZETA = 2.875, 0.2875


def decay(gait, f1: float, amplitude: float, lead: float, window: float, ctrl_dt: float, gains=None) -> dict:
    bridge = scaled(nominal_bridge(), first_frequency=f1)
    x_mid = bridge.deck_x0 + 0.5 * bridge.span
    phi_mid = float(deck_rows(bridge, x_mid)[0][0])
    sim = WalkSimulator(gait, bridge=bridge, ctrl_dt=ctrl_dt, gains=gains)
    sim.reset()
    while sim.q[0] < x_mid - lead:
        if not sim.step():
            raise RuntimeError(f"f1 = {f1} Hz: the walker fell before midspan ({sim.fall_reason})")
    plain, kicked = copy.deepcopy(sim), copy.deepcopy(sim)
    w1 = float(bridge.omega[0])
    kicked.etad = kicked.etad.copy()
    kicked.etad[0] += w1 * amplitude / abs(phi_mid)
    n = int(round(window / ctrl_dt))
    t, d, xs = np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        ok = plain.step() and kicked.step()
        if not ok:
            raise RuntimeError(f"f1 = {f1} Hz: a walker fell during the decay")
        t[i], d[i], xs[i] = plain.t, kicked.eta[0] - plain.eta[0], plain.q[0]
    fit = fit_damped_sinusoid(t, d, f1, 0.1)
    phi = float(np.mean([deck_rows(bridge, x)[0][0] for x in xs[:: max(1, n // 20)]]))
    return {"f1": float(bridge.first_frequency), "zeta1": float(bridge.zeta[0]), "omega1": w1, "phi": phi,
            "frequency": fit.frequency, "damping": fit.damping, "pole": fit.pole,
            "fit_rms_over_amplitude": fit.rms_residual / max(abs(fit.amplitude), 1e-30),
            "walker_mass": float(sim.body.total_mass)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--gait", default="normal")
    p.add_argument("--amplitude", type=float, default=5e-4, help="midspan amplitude of the kick, m")
    p.add_argument("--lead", type=float, default=0.6, help="torso this far before midspan at the kick, m")
    p.add_argument("--window", type=float, default=1.2, help="decay recorded for this long, s")
    p.add_argument("--ctrl-dt", type=float, default=0.002, help="record step, s")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plan", help="a gait file walked instead of --gait's shipped plan")
    p.add_argument("--gains", help="a gains tuner's record (JSON with gains_full) instead of the shipped gains")
    a = p.parse_args()
    walked, gains = a.gait, None
    if a.plan:
        walked = load_gait(a.plan)
    if a.gains:
        gains = load_tuned_gains(a.gains)
    rows = [decay(walked, f, a.amplitude, a.lead, a.window, a.ctrl_dt, gains) for f in F1]
    mass = rows[0]["walker_mass"]
    smd = identify_smd(np.array([r["pole"] for r in rows]), [r["omega1"] for r in rows], [r["zeta1"] for r in rows],
                       [r["phi"] for r in rows], mass)
    k = mass * (2 * math.pi * PEOPLE_F) ** 2
    c = 2 * PEOPLE_ZETA * math.sqrt(k * mass)
    for r in rows:
        s_p = coupled_poles(r["omega1"], r["zeta1"], r["phi"], mass, c, k)[0]
        r["people_smd"] = {"frequency": abs(s_p) / (2 * math.pi), "damping": -s_p.real / abs(s_p)}
    if a.json:
        print(json.dumps({"bridges": [{k: v for k, v in r.items() if k != "pole"} for r in rows],
                          "smd": smd.to_dict()}, indent=2))
        return
    print(f"walker: {a.plan or a.gait}{' with gains ' + a.gains if a.gains else ''}, mass {mass:.1f} kg, kick amplitude {a.amplitude * 1e3:.2f} mm at midspan")
    print(f"{'empty f1 (Hz)':>14} {'zeta1':>7} {'with walker f (Hz)':>19} {'zeta':>7} {'fit rms/A':>10} "
          f"{'people-SMD f (Hz)':>18} {'zeta':>7}")
    for r in rows:
        f_p, z_p = r["people_smd"]["frequency"], r["people_smd"]["damping"]
        print(f"{r['f1']:14.3f} {r['zeta1']:7.4f} {r['frequency']:19.3f} {r['damping']:7.3f} "
              f"{r['fit_rms_over_amplitude']:10.3f} {f_p:18.3f} {z_p:7.3f}")
    print(f"equivalent SMD (m = {mass:.1f} kg): f = {smd.frequency:.2f} Hz, zeta = {smd.damping:.2f} "
          f"(residual {smd.residual:.3f}); people (Shahabpoor, Pavic & Racic 2016): 2.75-3.0 Hz, zeta 0.275-0.30")
    if not math.isfinite(smd.damping):
        print("(no positive stiffness fits: the walker does not act as a SMD on these bridges)")


if __name__ == "__main__":
    main()
