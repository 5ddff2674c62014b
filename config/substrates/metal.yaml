# InSnBi alloy (Section 2): medium roughness (Ra 52.05 um). Eq. 22.
static_friction: 0.45837556649730987  # fitted to Table S4 (fit_model, docs/model.md); Fig. S2B is only a plot
dynamic_friction: 0.36670039063321397  # 0.8 x static, a common ratio for polymer films (kept by the fit)
stribeck_velocity_m_s: 0.005    # unknown: as paper
stribeck_exponent: 2.0          # unknown: as paper
friction_slope_s_per_m: 1.0e3   # k_t: as paper
adhesion_factor: 1.209337693071456  # fitted to Table S4 (fit_model): electroadhesion relative to the ideal parallel plate of Eqs. 16-20 with d = 25 um
