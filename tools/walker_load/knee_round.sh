#!/bin/bash
# The knee round (issue 15): q9's right-leg supporting points re-posed to people's knee
# (repose_leg.py: knee given, hip and ankle solved so the loaded contact points stay where the
# plan's inverse dynamics put them), then the anchor pipeline's polishes with the walked angles
# in the closed-loop term. Usage: tools/walker_load/knee_round.sh OUTDIR
set -euo pipefail
out=${1:-/work/knee}; mkdir -p "$out"
export PYTHONPATH=$PWD
py=python
$py tools/walker_load/repose_leg.py tools/walker_load/q9.json "$out/k1.json" 8:knee=-18 9:knee=-32 > "$out/k1.log"
$py tools/walker_load/repose_leg.py "$out/k1.json" "$out/k2.json" 0:knee=-7 15:knee=-7 > "$out/k2.log"
JR=6 $py tools/walker_load/polish.py "$out/k2.json" "$out/k3.json" 2000 > "$out/k3.log" 2>&1
W_ANGLES=5 W_DLF=50 W_MAXIMA=1 FOOTSTEPS=16 $py tools/walker_load/polish_closed.py "$out/k3.json" "$out/k4.json" 900 > "$out/k4.log" 2>&1
W_ANGLES=5 W_DLF=50 W_MAXIMA=2 FOOTSTEPS=16 $py tools/walker_load/polish_closed.py "$out/k4.json" "$out/k5.json" 900 > "$out/k5.log" 2>&1
$py tools/walker_load/accept_plan.py "$out/k5.json" > "$out/k5_accept.txt" 2>&1
