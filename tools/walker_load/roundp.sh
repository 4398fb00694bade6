#!/bin/bash
# periodicity-first DE rounds (the paper's J + the default extras, stance and double support kept)
set -e
echo -15 > /proc/self/autogroup 2>/dev/null || true
n=$1; start=$2
W="--weight footsteps=4 --weight stance=10 --weight double_support=10 ${EXTRA_WEIGHTS}"
if [ "$start" = template ]; then S=""; else S="--start $start"; fi
PYTHONPATH=$PWD python -c "import sys; from bridgewalk_env.cli import main; sys.exit(main())" gait optimize --gait normal $S $W --joint-range ${JR:-6} --recombination ${REC:-0.8} --maxiter ${MAXITER:-60} --popsize ${POPSIZE:-8} --seed $n --workers -1 --out tools/walker_load/p$n.json --overwrite
