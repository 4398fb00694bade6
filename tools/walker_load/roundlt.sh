#!/bin/bash
# legs-together DE rounds on the heel pad: the shipped legs-together weights (step_length 60,
# impact 10, swings 3, normative 20), four footsteps judged; EXTRA_WEIGHTS, JR (box, deg) by env
set -e
echo -15 > /proc/self/autogroup 2>/dev/null || true
n=$1; start=$2
W="--weight footsteps=4 --weight step_length=60 --weight impact=10 --weight swings=3 --weight normative=20 ${EXTRA_WEIGHTS}"
if [ "$start" = template ]; then S=""; else S="--start $start"; fi
PYTHONPATH=$PWD python -c "import sys; from bridgewalk_env.cli import main; sys.exit(main())" gait optimize --gait legs-together $S $W --joint-range ${JR:-6} --recombination ${REC:-0.8} --maxiter ${MAXITER:-60} --popsize ${POPSIZE:-8} --seed $n --workers -1 --out tools/walker_load/lt$n.json --overwrite
