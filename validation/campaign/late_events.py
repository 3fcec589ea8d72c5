#!/usr/bin/python3
"""Late events in a campaign's replicas, from their committed log bins: for
each replica with Delta = 10, the largest rise of K from one bin to the
next after tau = 1000, the plate's move (dX) and the backbone's elastic
energy change (U_backbone) across that step, and the largest plate move
between two bins anywhere after tau = 1000. A rise of K with the plate
moving is a rearrangement of the backbone; one without, a rattler's burst.

    /usr/bin/python3 validation/campaign/late_events.py validation/campaign/paper-friction
"""
import glob
import os
import sys

import numpy as np


def main(folder):
    print("replica          tau_of_rise  K_rise  K_before   K_after    dX_there   dU_there   max_dX_step")
    for f in sorted(glob.glob(os.path.join(folder, "replicas", "*-d10-*.bins.tsv"))):
        b = np.genfromtxt(f, names=True, skip_header=2, deletechars="")
        late = b[b["tau_mean"] > 1000.0]
        K, X, U = late["K"], late["dX"], late["U_backbone"]
        k = int(np.argmax(K[1:] / K[:-1])) + 1
        print(f"{os.path.basename(f)[:-len('.bins.tsv')]:16} {late['tau_mean'][k]:11.0f} {K[k] / K[k - 1]:7.1f} "
              f"{K[k - 1]:9.3g} {K[k]:9.3g} {X[k] - X[k - 1]:10.2g} {U[k] - U[k - 1]:10.2g} "
              f"{np.max(np.abs(np.diff(X))):12.2g}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
