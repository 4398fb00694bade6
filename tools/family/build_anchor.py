"""Build one gait-family anchor of the normal gait at a walked pace (reference body).

PYTHONPATH=$PWD python tools/family/build_anchor.py PACE NAME [OUTDIR [SOURCE]]
(environment GAINS: a gains tuner's record whose gains the closed-loop polishes and the
acceptance walk, default the shipped normal gains; the other polish_closed.py variables,
e.g. W_ANGLES and WALKED_PACE, pass through)

The steps (each one's gait file and log in OUTDIR, default /work/family; the kept anchor is
copied into bridgewalk_env/gait/data/ by hand after its acceptance is read):

1. ``warm_start.py``: SOURCE (default the shipped normal plan; better the nearest anchor
   built, a gait file) stretched to PACE by the walk ratio;
2. ``tools/walker_load/polish.py``: Powell on J (the shipped plan's recorded weights, the load
   terms included), box ±6°, 2000 evaluations;
3. ``tools/walker_load/polish_closed.py`` twice: Powell on J plus the closed loop's force shape
   (shipped normal gains, squeeze-free feed-forward, 16 footsteps), 900 evaluations each,
   W_DLF 50 and W_MAXIMA 1, then 2;
4. ``tools/walker_load/accept_plan.py``: issue 15's acceptance measures of the closed loop and
   20 perturbed starts.
"""
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def run(cmd, log, **env):
    print("+", " ".join(cmd), ">", log, flush=True)
    with open(log, "w") as f:
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT,
                       env={**os.environ, "PYTHONPATH": str(ROOT), **env})


def main():
    pace, name = float(sys.argv[1]), sys.argv[2]
    out = Path(sys.argv[3] if len(sys.argv) > 3 else "/work/family")
    source = sys.argv[4] if len(sys.argv) > 4 else "normal"
    out.mkdir(parents=True, exist_ok=True)
    py = sys.executable
    gains = [os.environ["GAINS"]] if os.environ.get("GAINS") else []
    w, p, c, d = (out / f"{name}_{s}.json" for s in ("warm", "polish", "closed1", "closed2"))
    run([py, "tools/family/warm_start.py", source, str(pace), str(w)], out / f"{name}_warm.log")
    run([py, "tools/walker_load/polish.py", str(w), str(p), "2000"], out / f"{name}_polish.log", JR="6")
    run([py, "tools/walker_load/polish_closed.py", str(p), str(c), "900", *gains], out / f"{name}_closed1.log",
        W_DLF="50", W_MAXIMA="1", FOOTSTEPS="16")
    run([py, "tools/walker_load/polish_closed.py", str(c), str(d), "900", *gains], out / f"{name}_closed2.log",
        W_DLF="50", W_MAXIMA="2", FOOTSTEPS="16")
    run([py, "tools/walker_load/accept_plan.py", str(d), *gains], out / f"{name}_accept.txt")
    print((out / f"{name}_accept.txt").read_text())


if __name__ == "__main__":
    main()
