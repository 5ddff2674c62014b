# Printer paper (Section 2): the smoothest ground (Ra 15.75 um). Friction law of Eq. 22. Loaded by robot_sim.presets.
static_friction: 0.46270957611207464  # fitted to Table S4 (fit_model, docs/model.md); Fig. S2B is only a plot
dynamic_friction: 0.3701676375244955  # 0.8 x static, a common ratio for polymer films (kept by the fit)
stribeck_velocity_m_s: 0.005    # unknown: static-to-dynamic transition over a few mm/s, well below the 1 m/s foot speeds
stribeck_exponent: 2.0          # unknown: the Gaussian Stribeck curve commonly used with Eq. 22's form
friction_slope_s_per_m: 1.0e3   # k_t: regularization over 1 mm/s, far below gait speeds (stable: friction is integrated implicitly); 1e4 (0.1 mm/s) left the 1e-5 s step 2.2 % off its dt -> 0 limit, 1e3 0.5 % (docs/model.md "Time step")
adhesion_factor: 1.5211782918496433  # fitted to Table S4 (fit_model): electroadhesion relative to the ideal parallel plate of Eqs. 16-20 with d = 25 um
