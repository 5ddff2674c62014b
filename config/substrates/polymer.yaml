# Frosted PVC (Section 2): the roughest ground (Ra 94.90 um) with the largest friction coefficient. Eq. 22.
static_friction: 0.5000008644578082  # fitted to Table S4 (fit_model, docs/model.md); Fig. S2B is only a plot
dynamic_friction: 0.4000007099615958  # 0.8 x static, a common ratio for polymer films (kept by the fit)
stribeck_velocity_m_s: 0.005    # unknown: as paper
stribeck_exponent: 2.0          # unknown: as paper
friction_slope_s_per_m: 1.0e3   # k_t: as paper
adhesion_factor: 1.4150940438288229  # fitted to Table S4 (fit_model): electroadhesion relative to the ideal parallel plate of Eqs. 16-20 with d = 25 um
