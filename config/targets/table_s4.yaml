# Measured gaits to fit the model to: Table S4 of the paper (tethered robot, 500 Vpp square wave, each substrate
# at the bias of best relative centripetal acceleration). Read by `fit_model --targets <this file>`.
# A lab fits its own robot by writing its own measurements in this form.
drive:
  vpp: 500.0
  freq_hz: 160.0        # inside the 143-190 Hz resonance band of samples #1-#4 (Table S2)
  waveform: square      # the experiments used square waves (Section 6)
# Biases searched for the best relative centripetal acceleration (left turns; the model is mirror-symmetric).
# Bias 0 must go straight; it starts the trends below.
bias_grid_v: [0.0, -25.0, -50.0, -75.0, -100.0, -150.0, -200.0, -250.0]   # Figs. S5-S7 span -250..250 V
best_bias_interior: true   # Fig. S10F/S11: a_r peaks at a moderate bias, not at the largest one
# Section 6 / Fig. S10D-E: at 500 Vpp the speed falls and the turning radius shrinks as |bias| grows.
trends: {speed_falls_with_bias: true, radius_falls_with_bias: true}
# Vertical motion over the bias grid after the transient (docs/model.md "Vertical motion"). Fig. S1F: the body's
# curvature under 500 Vpp reaches 15.9 1/m, a sagitta of k L^2 / 8 = 1.8 mm over the 30 mm body, so the arch
# height swings by at most ~2 mm; the pitch and roll are "very small" (Section 6), so the robot skips over the
# ground rather than flying: the feet rise at most 0.5 mm.
limits: {arch_stroke_mm: 2.0, hop_height_mm: 0.5}
# Fig. S11 / Section 6: the experiments' square drive moves the robot faster than the simulations' sine of the
# same Vpp: checked straight (bias 0) and at the best-a_r bias, which these biases are the candidates for.
square_faster_than_sine: {biases_v: [0.0, -75.0, -100.0, -150.0]}
seconds: 2.0            # simulated per point (320 drive periods); the first quarter is discarded as transient
substrates:             # preset name (config/substrates) -> measured speed during the turn and turning radius
  paper: {speed_mm_s: 139.0, turn_radius_mm: 28.0}
  polymer: {speed_mm_s: 109.0, turn_radius_mm: 21.0}
  metal: {speed_mm_s: 108.0, turn_radius_mm: 14.0}
# Robot preset fields to fit, with bounds. Other fields keep the --robot preset's values.
parameters:
  actuator_coefficient_n_per_v: [-1.5e-4, -5.0e-6]  # negative: the sign with which bias < 0 turns left
  damping_ratio: [0.05, 0.5]
  arch_rest_height_m: [0.003, 0.011]   # the 2 x 15 mm body arched to at most 47 degrees per half
  leg_height_m: [0.0005, 0.004]        # folded PI legs, a few mm at most
# Substrate preset fields to fit. Fig. S2B's friction coefficients are only plotted, and it measures friction
# against bias per substrate, so electroadhesion differs by ground (the metal one conducts). The text says polymer
# has the largest coefficient, hence its bounds above the others. dynamic_friction keeps each preset's ratio.
# The pad film thickness d stays at the preset's 25 um (a factor per ground scales the same product A eps_r / d^2).
substrate_parameters:
  paper: {static_friction: [0.15, 0.5], adhesion_factor: [0.2, 4.0]}
  polymer: {static_friction: [0.5, 0.9], adhesion_factor: [0.2, 4.0]}
  metal: {static_friction: [0.15, 0.5], adhesion_factor: [0.2, 4.0]}
