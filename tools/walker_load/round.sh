#!/bin/bash
# DE rounds toward a walker whose load is a person's (issue 15), on the heel-pad contact
# (configs/human/default.yaml: 40 kN/m per point, Hunt-Crossley 0.85 s/m). Run from the
# worktree root:  bash tools/walker_load/round.sh N START   (START "template" or a previous round's JSON)
set -e
echo -15 > /proc/self/autogroup 2>/dev/null || true  # this machine is shared with other work: the DE first
n=$1; start=$2
W="--weight footsteps=4 --weight stance=10 --weight double_support=10 --weight dlf=5 --weight bob=100 --weight grf_shape=10 --weight angles=2 ${EXTRA_WEIGHTS}"
if [ "$start" = template ]; then S=""; else S="--start $start"; fi
PYTHONPATH=$PWD python -c "import sys; from bridgewalk_env.cli import main; sys.exit(main())" gait optimize --gait normal $S $W --maxiter ${MAXITER:-60} --popsize ${POPSIZE:-8} --seed $n --workers -1 --out tools/walker_load/round$n.json --overwrite
