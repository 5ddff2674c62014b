# Printer paper (Section 2): the smoothest ground (Ra 15.75 um). Friction law of Eq. 22. Loaded by robot_sim.presets.
static_friction: 0.35           # unknown number (Fig. S2B is a plot): PI on paper, lowest of the three as the roughness order suggests
dynamic_friction: 0.28          # unknown: 0.8 x static, a common ratio for polymer films
stribeck_velocity_m_s: 0.005    # unknown: static-to-dynamic transition over a few mm/s, well below the 1 m/s foot speeds
stribeck_exponent: 2.0          # unknown: the Gaussian Stribeck curve commonly used with Eq. 22's form
friction_slope_s_per_m: 1.0e4   # k_t: regularization over 0.1 mm/s, far below gait speeds (stable: friction is integrated implicitly)
adhesion_factor: 1.0            # a dielectric ground: the ideal parallel-plate adhesion of Eqs. 16-20 (scaled by the fit)
