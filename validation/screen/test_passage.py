#!/usr/bin/python3
"""The passage detector of passage.py on curves whose answer is known
(ctest screen_passage_detector):

- an exact Eq. 1 curve (psi1 = 1.3, psi2 = 1.8, tau_c = 7000): its running
  exponent rises monotonically to psi2 and never exceeds it, so there is no
  passage, whatever the error bars;
- an overshoot (psi = 0.8 to tau = 200, then 4.0 on [2000, 1e4], 2.0 after):
  the passage is found where psi is 4.0, its early plateau at 0.8;
- the same overshoot with error bars as large as the overshoot: nothing is
  significant, so no passage (the detector cannot be made to see noise).
Exit 0 when all hold.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from passage import detect  # noqa: E402

centres = [10 ** ((b + 0.5) / 10) for b in range(15, 50)]  # 35.5 ... 8.9e4, the bins' middles
fails = []


def psi_eq1(t, psi1=1.3, psi2=1.8, tau_c=7000.0):
    s = t / tau_c
    return psi1 + (psi2 - psi1) * s / (1 + s)


eq1 = [psi_eq1(t) for t in centres]
found = detect(centres, eq1, [0.01] * len(centres), late=psi_eq1(5.5e4), se_late=0.01)
if found["passage"] is not None:
    fails.append(f"Eq. 1 gave a passage: {found}")

over = [0.8 if t < 200 else (4.0 if 2000 <= t <= 1e4 else 2.0) for t in centres]
found = detect(centres, over, [0.1] * len(centres), late=2.0, se_late=0.05)
p = found["passage"]
if p is None:
    fails.append("the overshoot gave no passage")
else:
    if not (2000 <= p["from"] <= 2300 and 8900 <= p["to"] <= 1e4 and p["peak"] == 4.0):
        fails.append(f"the overshoot's passage {p}, expected 2000-1e4 at psi 4.0")
    if found["early"] is None or abs(found["early"]["psi"] - 0.8) > 1e-12 or found["early"]["to"] > 200:
        fails.append(f"the early plateau {found['early']}, expected psi 0.8 before tau = 200")

found = detect(centres, over, [2.0] * len(centres), late=2.0, se_late=0.5)
if found["passage"] is not None:
    fails.append(f"a passage within the errors was reported: {found['passage']}")

for f in fails:
    print("FAIL", f)
print("passage detector:", "ok" if not fails else f"{len(fails)} failure(s)")
sys.exit(1 if fails else 0)
