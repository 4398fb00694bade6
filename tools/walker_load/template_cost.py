"""J (round weights: footsteps 4, stance 10, double support 10, rolling 10, swings 3,
grf_shape 5) and its terms for the normal template with yaml overrides, under inverse
dynamics. Usage: template_cost.py [KEY=VALUE ...]"""
import sys, tempfile, yaml
from dataclasses import replace
from bridgewalk_env.human import HumanBody
from bridgewalk_env.gait.template import template_plan
from bridgewalk_env.gait.inverse_dynamics import CostWeights, footstep_cost
from bridgewalk_env.config import default_config_path
raw = yaml.safe_load(open(default_config_path("gait", "normal.yaml")))
for kv in sys.argv[1:]:
    k, v = kv.split("="); raw[k] = yaml.safe_load(v)
with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
    yaml.safe_dump(raw, f); path = f.name
body = HumanBody.default()
plan = template_plan("normal", body, path)
w = replace(CostWeights(), footsteps=4, stance=10, double_support=10, rolling=10, swings=3, grf_shape=5)
j, terms = footstep_cost(plan, body, w, details=True)
print(f"J {j:.3f}", {k: round(float(v), 4) for k, v in terms.items() if isinstance(v, (int, float))})
