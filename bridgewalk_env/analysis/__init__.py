"""Analysis of simulated walks: deck serviceability, walking-force harmonics, code load model.

- :mod:`.serviceability`: peak and running-RMS deck acceleration, Sétra 2006 comfort
  classes, EN 1990 Annex A2 check, HiVoSS critical frequency ranges (numpy only)
- :mod:`.harmonics`: dynamic load factors α_i and phases of a force history by least
  squares at the pacing frequency and its harmonics; pacing-frequency detection
- :mod:`.stability`: Hof's margin of stability at heel strikes, Floquet multipliers of
  the baseline's stride map, the critical-compliance searches (crossing and success
  rate); numpy at import, the simulator where it is used
- :mod:`.loads`: the Sétra / Bachmann–Ammann moving harmonic force of one walker on the
  reduced bridge (compiled), frequency sweeps and their plot (imported on use: numba)

Physics only: no gymnasium, stable-baselines3 or torch.
"""

from .harmonics import HarmonicFit, detect_pacing_frequency, fit_harmonics
from .serviceability import ServiceabilityResult, assess, setra_comfort_class
from .stability import (BaselineStepMap, CriticalSearch, FloquetResult, HeelStrikeMargins, SuccessRateSearch,
                        baseline_floquet, extrapolated_com, find_critical_compliance, fixed_point,
                        floquet_multipliers, margin_of_stability, margins_at_heel_strikes, success_rate_search)

__all__ = [
    "BaselineStepMap",
    "CriticalSearch",
    "FloquetResult",
    "HarmonicFit",
    "HeelStrikeMargins",
    "SuccessRateSearch",
    "baseline_floquet",
    "extrapolated_com",
    "find_critical_compliance",
    "fixed_point",
    "floquet_multipliers",
    "margin_of_stability",
    "margins_at_heel_strikes",
    "success_rate_search",
    "ServiceabilityResult",
    "assess",
    "detect_pacing_frequency",
    "fit_harmonics",
    "setra_comfort_class",
]
