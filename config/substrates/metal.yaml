# InSnBi alloy (Section 2): medium roughness (Ra 52.05 um). Eq. 22.
static_friction: 0.45           # unknown number (Fig. S2B is a plot): between paper and polymer, as the roughness order
dynamic_friction: 0.36          # unknown: 0.8 x static, a common ratio for polymer films
stribeck_velocity_m_s: 0.005    # unknown: as paper
stribeck_exponent: 2.0          # unknown: as paper
friction_slope_s_per_m: 1.0e4   # k_t: as paper
adhesion_factor: 1.0            # a conducting ground; starts at the ideal parallel plate (scaled by the fit)
