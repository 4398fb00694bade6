#!/bin/bash
# tune the legs-together baseline on the branch's legs_together.json (graded score)
set -e
echo ${PRIO:--15} > /proc/self/autogroup 2>/dev/null || true
n=$1
PYTHONPATH=$PWD python -c "import sys; from bridgewalk_env.cli import main; sys.exit(main())" gait tune --gait legs-together --graded ${LOAD} --maxiter ${MAXITER:-12} --popsize ${POPSIZE:-6} --seed $n --starts ${STARTS:-3} --steps ${STEPS:-16} --workers -1 --out runs/load/tune_lt$n.json --overwrite
