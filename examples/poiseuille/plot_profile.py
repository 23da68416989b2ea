"""Plots the Poiseuille profile written by poiseuille_channel (Eq. A2)."""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

csv_path, png_path = sys.argv[1], sys.argv[2]
d = np.genfromtxt(csv_path, delimiter=",", names=True)
fig, (ax, ax_err) = plt.subplots(1, 2, figsize=(10, 4))
ax.plot(d["u_exact_over_umax"], d["y_over_D"], "k-", label="Eq. A2")
ax.plot(d["u_bgk_over_umax"], d["y_over_D"], "o", mfc="none", ms=4, label="BGK")
ax.plot(d["u_trt_over_umax"], d["y_over_D"], "x", ms=3, label="TRT, $\\Lambda=3/16$")
ax.set_xlabel("$u_x / U_{max}$")
ax.set_ylabel("$y / D$")
ax.legend()
ax.set_title("Planar Poiseuille flow, 10 x 101, $\\tau = 1.1$")
for key, label in (("u_bgk_over_umax", "BGK"), ("u_trt_over_umax", "TRT")):
    err = np.abs(d[key] - d["u_exact_over_umax"])
    ax_err.semilogx(np.maximum(err, 1e-17), d["y_over_D"], label=label)
ax_err.set_xlabel("$|u - u_{exact}| / U_{max}$")
ax_err.set_ylabel("$y / D$")
ax_err.legend()
fig.tight_layout()
fig.savefig(png_path, dpi=120)
