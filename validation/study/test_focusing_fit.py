"""The focusing-number fit (focusing_fit.fit_focusing, Eq. 29-30) on
made-up P_f of the full preset's grid: the scale degeneracy that makes n
held, recovery of the parameters and of the scale-free invariants from
exact data written out here independently, and a flat P_f (no migration),
which leaves parameters at their bounds."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from focusing_fit import PAPER, fit_focusing, pf_model  # noqa: E402
from study_check import check, exit_status  # noqa: E402

PHIS, RE0S = (0.01, 0.05, 0.10, 0.20, 0.30, 0.40, 0.50), (4, 20, 40, 100)


def pf_eq30(re0, phi, m, n, a, b, c):
    """Eq. 29-30 as the paper writes them: F_c = Re_0^m / phi^n,
    P_f = 1 - a exp(-b (log10 F_c)^c)."""
    return 1.0 - a * math.exp(-b * math.log10(re0 ** m / phi ** n) ** c)


def cases(m, n, a, b, c):
    return [dict(re0=re0, phi=phi, pf=pf_eq30(re0, phi, m, n, a, b, c), pf_err=0.01) for phi in PHIS for re0 in RE0S]


# (k m, k n, b k^-c) is the same law for every k: why n is held.
m, n, a, b, c = 0.5, 2.33, 0.45, 0.02, 6.0
for k in (0.5, 2.0):
    same = max(abs(pf_eq30(re0, phi, k * m, k * n, a, b * k ** -c, c) - pf_eq30(re0, phi, m, n, a, b, c))
               for phi in PHIS for re0 in RE0S)
    check(f"(k m, k n, b k^-c) with k = {k}: the same P_f (largest difference {same:.1e})", same < 1e-12)
check("the analysis's model is Eq. 29-30",
      abs(pf_model((40.0, 0.1), m, n, a, b, c) - pf_eq30(40, 0.1, m, n, a, b, c)) < 1e-14)

# Exact data on the paper's scale (n = 2.33), parameters away from the fit's start (the paper's).
fit = fit_focusing(cases(m, n, a, b, c))
got = {key: fit[key] for key in "mabc"}
check(f"fitted, n held at the paper's {PAPER['n']}", fit["status"] == "fitted" and fit["n_held"] and fit["n"] == PAPER["n"])
check(f"exact data: m, a, b, c recovered to 1e-3 ({got})",
      all(abs(got[key] - want) <= 1e-3 * want for key, want in (("m", m), ("a", a), ("b", b), ("c", c))))
check(f"exact data: no parameter at a bound ({fit['at_bounds']}), residual {fit['rms_residual']:.1e}",
      fit["at_bounds"] == [] and fit["rms_residual"] < 1e-6)

# Exact data on another scale (n = 1.5): the invariants n / m and b n^c come back.
k = 1.5 / n
fit = fit_focusing(cases(k * m, 1.5, a, b * k ** -c, c))
inv = fit["invariants"]
check(f"another scale: n / m = {inv['n_over_m']:.4f} (made with {n / m:.4f}), b n^c = {inv['b_n_c']:.4f} "
      f"(made with {b * n ** c:.4f})",
      abs(inv["n_over_m"] - n / m) < 1e-3 * n / m and abs(inv["b_n_c"] - b * n ** c) < 1e-3 * b * n ** c)

# No migration: P_f the same everywhere; the law's F_c dependence is not determined.
flat = fit_focusing([dict(r, pf=0.42) for r in cases(m, n, a, b, c)])
check(f"flat P_f: parameters at the fit's bounds ({flat['at_bounds']})", len(flat["at_bounds"]) >= 2)
sys.exit(exit_status())
