"""The documents state the headline numbers that ``pretrained/report.json`` holds.

``python evaluate.py`` (no ``--model``: the shipped policy) writes ``pretrained/report.json``;
it is the one source of the evaluation numbers the documents quote. Re-training or a
physics change: re-run ``python evaluate.py --overwrite`` and fix what this test flags.

Marker convention
-----------------
A number taken from the report is followed *immediately* by an HTML comment naming where
it is in the report (Markdown renders the comment invisibly)::

    the baseline up to 150<!--report:baseline.critical_compliance-->
    (f1 = 0.83<!--report:baseline.critical_first_frequency--> Hz)
    **729**<!--report:learned.critical_compliance-->    (bold stars may sit between)
    95 %<!--report:baseline.rigid.success_rate%-->      (a trailing % in the key: x 100)

* The key is a dotted path into report.json; a first part that names a controller
  (``baseline``, ``learned``) is looked up in ``report["controllers"]``; integers index
  lists (``baseline.search.bracket.1``).
* The stated number is compared with the report's value rounded to as many decimals as
  the document writes (``150`` = 149.6 rounded to an integer, ``0.83`` = 0.825 to 2).
* Only spaces, ``*`` and ``%`` may stand between the number and its marker.

Every *unmarked* statement of a critical compliance is an error, so a new or re-worded
statement cannot slip past: the test looks for a number right after "critical
[compliance|c] [of|=|is|...]", after "up to c =" / "up to compliance", after
"<baseline|policy|learned|PPO> up to", and for "f1 = <number>" within a short distance
after any of these (the critical compliance's first frequency). Such a number must carry a
``<!--report:KEY-->`` marker, or — for a number that is deliberately not the report's (an
older policy, the old baseline) — ``<!--not-report: why-->``. Files without headline
numbers (the YAML configs, train.py) point to pretrained/report.json in words and are
swept all the same.

Also checked: the report is the default evaluation of the shipped policy, the documents
agree on how long the default training run takes (the measurement in pretrained/README.md)
and on the step count of the best model of the default run (pretrained/ppo_s0/evaluations.json).
"""

from __future__ import annotations

import importlib.util
import json
import math
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "pretrained" / "report.json"
DOCUMENTS = ["README.md", "docs/agents.md", "docs/env.md", "docs/experiments.md", "pretrained/README.md", "train.py",
             "configs/env/bridgewalk.yaml", "configs/agents/ppo.yaml", "configs/agents/sac.yaml",
             "configs/agents/td3.yaml"]
#: the controllers of the default evaluation and the key of each one's critical f1 (the
#: baseline's single search reports ``critical_first_frequency``; the PPO seeds' aggregate
#: ``critical_f1``, the f1 of their IQM)
CONTROLLERS = {"baseline": "critical_first_frequency", "ppo": "critical_f1"}

NUMBER = r"(?<![\w.])(?P<num>-?\d+(?:\.\d+)?)"
MARKER = re.compile(NUMBER + r"(?P<gap>[ *%]*)<!--report:(?P<key>[^>]*?)-->")
ANY_MARKER = re.compile(r"<!--report:")
COVERED = re.compile(r"[ *%]*<!--(?:report:|not-report)")
# a number stated as a critical compliance (case-insensitive; across line breaks and the
# comment characters of YAML/Python)
CRITICAL = [
    re.compile(r"critical(?:\s+compliance|\s+c\b)?(?:\s+(?:of|is|was|at|by))?[\s#(*|:=≈~]*" + NUMBER, re.I),
    re.compile(r"up\s+to\s+(?:c\s*[=≈]\s*|compliance\s+)" + NUMBER, re.I),
    re.compile(r"(?:baseline|policy|learned|ppo)\S*\s+up\s+to\s+" + NUMBER, re.I),
]
F1_AFTER = re.compile(r"f1\s*[=≈]\s*" + NUMBER)
F1_WINDOW = 80  # characters after a critical compliance in which its f1 is looked for


@pytest.fixture(scope="module")
def report() -> dict:
    assert REPORT.exists(), "pretrained/report.json missing: run `python evaluate.py`"
    return json.loads(REPORT.read_text())


def resolve(report: dict, key: str) -> float:
    scale = 100.0 if key.endswith("%") else 1.0
    parts = key.rstrip("%").split(".")
    node = report["controllers"] if parts[0] in report["controllers"] else report
    for part in parts:
        if isinstance(node, list):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            raise KeyError(f"no {part!r} in report.json on the way to {key!r}")
    if not isinstance(node, (int, float)) or isinstance(node, bool):
        raise KeyError(f"{key!r} in report.json is {node!r}, not a number")
    return float(node) * scale


def stated_matches(stated: str, value: float) -> bool:
    decimals = len(stated.split(".")[1]) if "." in stated else 0
    return math.isclose(float(stated), round(value, decimals), rel_tol=0.0, abs_tol=1e-9)


def line_of(text: str, pos: int) -> str:
    n = text.count("\n", 0, pos) + 1
    return f"line {n}: {text.splitlines()[n - 1].strip()[:160]}"


def markers(text: str):
    return list(MARKER.finditer(text))


def check_marked(name: str, text: str, report: dict) -> list[str]:
    errors = []
    found = {m.start("key") - len("<!--report:") for m in markers(text)}
    for m in ANY_MARKER.finditer(text):
        if m.start() not in found:
            errors.append(f"{name} {line_of(text, m.start())}: a report marker without a number right before it")
    for m in markers(text):
        try:
            value = resolve(report, m["key"])
        except (KeyError, IndexError, ValueError) as exc:
            errors.append(f"{name} {line_of(text, m.start())}: {exc}")
            continue
        if not stated_matches(m["num"], value):
            errors.append(f"{name} {line_of(text, m.start())}: states {m['num']} for {m['key']}, "
                          f"pretrained/report.json has {value:.6g}")
    return errors


def check_unmarked(name: str, text: str) -> list[str]:
    errors = []
    ends = []
    for pattern in CRITICAL:
        for m in pattern.finditer(text):
            ends.append(m.end("num"))
            if not COVERED.match(text, m.end("num")):
                errors.append(f"{name} {line_of(text, m.start('num'))}: critical compliance {m['num']} "
                              "without a <!--report:...--> (or <!--not-report: why-->) marker")
    ends += [m.end("num") for m in markers(text) if m["key"].endswith("critical_compliance")]
    for end in ends:
        for f in F1_AFTER.finditer(text, end, min(len(text), end + F1_WINDOW)):
            if not COVERED.match(text, f.end("num")):
                errors.append(f"{name} {line_of(text, f.start('num'))}: f1 = {f['num']} next to a critical "
                              "compliance without a <!--report:...--> marker")
    return sorted(set(errors))


@pytest.mark.parametrize("name", DOCUMENTS)
def test_stated_numbers_are_the_reports(name, report):
    text = (ROOT / name).read_text(encoding="utf-8")
    errors = check_marked(name, text, report) + check_unmarked(name, text)
    assert not errors, "\n".join(errors)


@pytest.mark.parametrize("name", ["README.md", "docs/agents.md"])
def test_the_headline_is_stated(name, report):
    """The README and docs/agents.md do state both critical compliances and their f1 (so a
    document cannot pass by losing its markers)."""
    keys = {m["key"] for m in markers((ROOT / name).read_text(encoding="utf-8"))}
    for c, f1 in CONTROLLERS.items():
        assert {f"{c}.critical_compliance", f"{c}.{f1}"} <= keys, (name, c)


def test_the_report_is_the_default_evaluation_of_the_shipped_policy(report):
    spec = importlib.util.spec_from_file_location("evaluate_cli", ROOT / "evaluate.py")
    evaluate = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(evaluate)
    defaults = evaluate.parser().parse_args([])
    s = report["settings"]
    assert (s["n_episodes"], s["seed"], s["c_min"], s["c_max"], s["n_grid"], s["rel_tol"], s["threshold"]) == (
        defaults.n_episodes, defaults.seed, defaults.c_min, defaults.c_max, defaults.n_grid, defaults.rel_tol,
        defaults.threshold)
    from agents.loading import pretrained_runs

    shipped = [str((run / "best_model.zip").relative_to(ROOT)) for run in pretrained_runs(ROOT / "pretrained")]
    assert len(shipped) >= 5
    assert [j["source"] for j in report["metadata"]["jobs"] if j["kind"] == "model"] == shipped
    assert set(report["controllers"]) == set(CONTROLLERS)
    base = report["controllers"]["baseline"]
    assert base["search"]["status"] == "found"  # the docs state a number, not "> c_max"
    assert base["floquet"]["status"] == "ok"
    assert [r["source"] for r in report["controllers"]["ppo"]["runs"]] == shipped
    # a number or "> 1000" (passes every compliance of the range), never a search that failed
    assert all(r["search"]["status"] in ("found", "above_range") for r in report["controllers"]["ppo"]["runs"])


def test_the_marker_check_can_fail(report):
    base = report["controllers"]["baseline"]["critical_compliance"]
    good = f"the baseline up to {base:.0f}<!--report:baseline.critical_compliance-->"
    assert not check_marked("x", good, report) and not check_unmarked("x", good)
    assert check_marked("x", f"the baseline up to {base + 5:.0f}<!--report:baseline.critical_compliance-->", report)
    assert not check_marked("x", f"up to {round(base, 1)}<!--report:baseline.critical_compliance-->", report)
    assert check_marked("x", f"up to {round(base, 1) + 0.1:.1f}<!--report:baseline.critical_compliance-->", report)
    assert check_unmarked("x", "# about 4x the baseline's critical compliance\n# (251: the largest c")
    assert check_unmarked("x", "it completes 90 % up to compliance 1000 (f1 = 0.32 Hz)")
    assert check_unmarked("x", f"up to {base:.0f}<!--report:baseline.critical_compliance--> (f1 = 0.83 Hz)")
    assert check_marked("x", "critical compliance <!--report:baseline.critical_compliance-->", report)
    assert check_marked("x", "critical compliance 150<!--report:baseline.critical_compliancee-->", report)
    assert not check_unmarked("x", "critical compliance 251<!--not-report: the old baseline-->")


# --- the default training run: its duration and the step of the best model ----------------

def minutes_measured() -> float:
    """The measured default run in pretrained/README.md: '..., 1.5 M steps (7 min 4 s on ...'."""
    m = re.search(r"M steps \((\d+) min (\d+) s", (ROOT / "pretrained" / "README.md").read_text(encoding="utf-8"))
    assert m, "pretrained/README.md no longer states the measured duration of the default run"
    return int(m[1]) + int(m[2]) / 60


# "the default run ... ~7 min", "train.py --algo ppo ... (~7 min", "shipped defaults ... (about 7 minutes"
TRAINING_TIME = re.compile(r"(?:default run|shipped defaults|train\.py --algo ppo\b)[\s\S]{0,120}?"
                           r"(?:~|≈|about)\s*(?P<min>\d+)\s*min(?:utes)?\b", re.I)


@pytest.mark.parametrize("name", ["README.md", "train.py", "pretrained/README.md", "configs/agents/ppo.yaml"])
def test_the_default_run_takes_what_was_measured(name):
    text = (ROOT / name).read_text(encoding="utf-8")
    stated = [int(m["min"]) for m in TRAINING_TIME.finditer(text)]
    assert stated, f"{name}: no '(default run|train.py --algo ppo) ... ~N min' statement found"
    assert all(s == round(minutes_measured()) for s in stated), (name, stated, minutes_measured())


def test_the_best_model_step_is_the_validation_records():
    history = json.loads((ROOT / "pretrained" / "ppo_s0" / "evaluations.json").read_text())
    # agents/callbacks.py: best = highest success rate, ties by distance; the first such is kept
    best = max(history, key=lambda h: (h["success_rate"], h["distance_mean"]))["timesteps"]
    ppo = (ROOT / "configs" / "agents" / "ppo.yaml").read_text(encoding="utf-8")
    m = re.search(r"best model \(validation, at ([\d.e+]+)\)", ppo)
    assert m and float(m[1]) == best, (m and m[1], best)
    readme = (ROOT / "pretrained" / "README.md").read_text(encoding="utf-8")
    m = re.search(r"reached at the (?:last|[\w ]+) evaluation, ([\d.]+) M steps", readme)
    assert m and float(m[1]) * 1e6 == best, (m and m[1], best)
    assert "reached at the last evaluation" not in readme or best == history[-1]["timesteps"]


def test_evaluate_keeps_the_shipped_report_unless_asked():
    """`python evaluate.py` writes into pretrained/: an existing report is refused without
    --overwrite, before any evaluation, and nothing there is touched."""
    import hashlib
    import subprocess
    import sys

    before = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in REPORT.parent.iterdir() if p.is_file()}
    p = subprocess.run([sys.executable, str(ROOT / "evaluate.py"), "--no-floquet"], capture_output=True, text=True,
                       timeout=300, cwd=ROOT)
    assert p.returncode == 2 and "--overwrite" in p.stderr and "report.json" in p.stderr, p.stderr
    after = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in REPORT.parent.iterdir() if p.is_file()}
    assert after == before
