"""Write a tune record's gains into configs/control/baseline.yaml for its gait (comments
above the gait's block kept; the gait's own lines replaced).
PYTHONPATH=$PWD python tools/walker_load/setgains.py runs/load/tuneN.json "comment line" """
import json, re, sys
rec = json.load(open(sys.argv[1])); g = rec["gains_full"]; gait = rec["gait"].replace("-", "_")
note = sys.argv[2] if len(sys.argv) > 2 else f"gains from {sys.argv[1]} (robustness {rec['robustness_before']:.3f} -> {rec['robustness']:.3f})"
path = "configs/control/baseline.yaml"
text = open(path).read()
lines = text.split("\n")
start = lines.index(f"{gait}:")
end = start + 1
while end < len(lines) and (lines[end].startswith(" ") or lines[end] == ""):
    end += 1
j = lambda d: "{" + ", ".join(f"{k}: {v:.4f}" for k, v in d.items()) + "}"
b = g["balance"]
block = [f"{gait}:", f"  # walker-load branch: {note}"] + ([f"  feedforward_from: {g['feedforward_from']}"] if g.get("feedforward_from") else []) + (
         [f"  feedforward_double_support: {g['feedforward_double_support']}"] if g.get("feedforward_double_support", "pads") != "pads" else []) + [
         f"  kp: {j(g['kp'])}   # N m/rad", f"  kd: {j(g['kd'])}       # N m s/rad",
         f"  torque_limit: {{hip: {g['torque_limit']['hip']}, knee: {g['torque_limit']['knee']}, ankle: {g['torque_limit']['ankle']}}}  # N m",
         "  balance:", f"    torso_kp: {b['torso_kp']:.4f}         # N m/rad", f"    torso_kd: {b['torso_kd']:.4f}          # N m s/rad",
         f"    swing_velocity_gain: {b['swing_velocity_gain']:.4f} # rad per m/s"]
if b.get("plan_torso"):
    block.append("    plan_torso: true            # hold the torso at the plan's pitch (inverse dynamics), not upright")
if b.get("double_support_lead"):
    block.append(f"    double_support_lead: {b['double_support_lead']}    # the leading leg takes the torso once it carries this share of the load")
lines[start:end] = block
open(path, "w").write("\n".join(lines))
