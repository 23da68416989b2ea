"""The paper's focusing number F_c = Re_0^m / phi^n and its law for P_f,
P_f = 1 - a exp(-b (log10 F_c)^c) (Liu & Wu, Eq. 29-30), and their fit to
a campaign's cases, with one-sigma errors, beside the paper's parameters."""
import numpy as np
from scipy.optimize import curve_fit

PAPER = {"m": 0.36, "n": 2.33, "a": 0.50, "b": 0.01, "c": 6.51}


def focusing_number(re0, phi, m, n):
    return re0 ** m / phi ** n


def pf_law(fc, a, b, c):
    return 1.0 - a * np.exp(-b * np.log10(fc) ** c)


def pf_model(x, m, n, a, b, c):
    re0, phi = x
    return pf_law(focusing_number(re0, phi, m, n), a, b, c)


def fit_focusing(results):
    """Eq. 29-30 fitted to the cases, with n held at the paper's.

    The five parameters are one too many: log F_c = m log Re_0 - n log phi,
    so (k m, k n, b k^-c) gives the same P_f for every k > 0, and a fit of
    all five has a singular covariance even on exact data. Holding n fixes
    the scale of F_c (the paper's, so that m, b and its regimes F_c- ~ 30,
    F_c+ ~ 300 compare directly); what the cases determine is n / m, a, c
    and b n^c (its `invariants`)."""
    x = np.array([[r["re0"] for r in results], [r["phi"] for r in results]], float)
    y = np.array([r["pf"] for r in results])
    sigma = np.array([max(r["pf_err"], 0.02) for r in results])
    n = PAPER["n"]
    p0 = [PAPER[k] for k in "mabc"]
    bounds = ([0.0, 0.01, 1e-5, 0.5], [3.0, 1.0, 10.0, 15.0])
    if len(results) < 5:
        return {"status": f"not fitted: {len(results)} cases (at least 5 needed for 4 parameters)"}
    try:
        p, cov = curve_fit(lambda x, m, a, b, c: pf_model(x, m, n, a, b, c), x, y, p0=p0, sigma=sigma,
                           bounds=bounds, maxfev=20000)
    except (RuntimeError, ValueError) as e:
        return {"status": f"fit failed: {e}"}
    err = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else np.full(4, np.nan)
    out = {"status": "fitted", "cases": len(results), "n": n, "n_err": 0.0, "n_held": True}
    for k, v, e in zip("mabc", p, err):
        out[k], out[k + "_err"] = float(v), float(e)
    # A parameter the optimiser left at (or within 0.1 % of the range of) a
    # bound is not determined by the cases.
    out["at_bounds"] = [k for k, v, lo, hi in zip("mabc", p, *bounds) if min(v - lo, hi - v) <= 1e-3 * (hi - lo)]
    out["invariants"] = focusing_invariants(out["m"], n, out["b"], out["c"])
    out["paper_invariants"] = focusing_invariants(PAPER["m"], PAPER["n"], PAPER["b"], PAPER["c"])
    out["rms_residual"] = float(np.sqrt(np.mean((pf_model(x, p[0], n, *p[1:]) - y) ** 2)))
    out.update(fit_exponents_with_paper_shape(x, y, sigma))
    return out


def focusing_invariants(m, n, b, c):
    """What P_f of Eq. 29-30 depends on, whatever the scale of F_c: n / m and
    b n^c (with a and c)."""
    return {"n_over_m": n / m if m > 0 else float("inf"), "b_n_c": b * n ** c}


def fit_exponents_with_paper_shape(x, y, sigma):
    """The focusing number's exponents m, n with the law's shape a, b, c held
    at the paper's (Eq. 30), and the RMS misfit of the paper's own five
    parameters: what the data say about F_c when five free parameters are
    more than they can fix."""
    shape = (PAPER["a"], PAPER["b"], PAPER["c"])
    out = {"paper_rms_residual": float(np.sqrt(np.mean((pf_model(x, PAPER["m"], PAPER["n"], *shape) - y) ** 2)))}
    try:
        p, cov = curve_fit(lambda x, m, n: pf_model(x, m, n, *shape), x, y, p0=[PAPER["m"], PAPER["n"]],
                           sigma=sigma, bounds=([0.0, 0.1], [3.0, 6.0]), maxfev=20000)
    except (RuntimeError, ValueError) as e:
        return dict(out, shape_fixed_status=f"fit failed: {e}")
    err = np.sqrt(np.diag(cov)) if np.all(np.isfinite(cov)) else np.full(2, np.nan)
    return dict(out, shape_fixed_status="fitted", shape_fixed_m=float(p[0]), shape_fixed_m_err=float(err[0]),
                shape_fixed_n=float(p[1]), shape_fixed_n_err=float(err[1]),
                shape_fixed_rms_residual=float(np.sqrt(np.mean((pf_model(x, *p, *shape) - y) ** 2))))
