#!/bin/bash
# tune the normal baseline on the branch's normal.json (graded score + load factor)
set -e
echo ${PRIO:--15} > /proc/self/autogroup 2>/dev/null || true
n=$1
PYTHONPATH=$PWD python -c "import sys; from bridgewalk_env.cli import main; sys.exit(main())" gait tune --gait normal --graded ${LOAD} --maxiter ${MAXITER:-12} --popsize ${POPSIZE:-6} --seed $n --starts ${STARTS:-4} --steps ${STEPS:-16} --workers -1 --out runs/load/tune$n.json --overwrite
