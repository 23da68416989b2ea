"""The study's channel and fluid as examples/dense_channel/run_case.sh sets
them up (Liu & Wu, Table I): what the analysis and its tools need to turn
dumps into channel coordinates and speeds."""
D_CELLS, L_CELLS = 100, 500  # channel width D and length [cells]
DX = 4e-5  # cell size [m]
LAMBDA = 150  # DEM steps per LBM step (the deck's subcycle)
NU = 1e-6  # kinematic viscosity [m^2/s]: U_max,0 = 1.5 Re_0 nu / D


def uniform_pf(d):
    """P_f of disk centres spread uniformly over [r, D - r]: where P_f stays
    when nothing migrates and the packing is uniform (|y_r| <= 1 - d / D)."""
    return (0.5 - d / D_CELLS) / (1.0 - d / D_CELLS)
