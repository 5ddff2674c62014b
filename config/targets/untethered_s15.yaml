# Measured gaits to fit the untethered robot to: Fig. S15B and Section 8 of the paper (the 240 mg untethered
# robot, BL 24 mm, straight-line speed against the payload mounted 6 mm ahead of the centre). Read by
# `fit_model --targets <this file> --robot untethered`; docs/model.md "The untethered robot" has the fit.
drive:
  vpp: 500.0
  freq_hz: 410.0        # the board's 555 timer (Section 8); inside the 380-420 Hz resonance band
  waveform: square      # the board's output
# Straight-line speed (bias 0) on this ground, in body lengths per second. The paper does not name the ground
# of Fig. S15B; paper is the smoothest of Section 2's three and the one the tethered fit matched best.
payload_substrate: paper
payloads:
  - {payload_mass_kg: 0.0, speed_bl_s: 3.4}       # "without any payload ... 3.4 BL/s"
  - {payload_mass_kg: 1.66e-3, speed_bl_s: 1.2}   # battery, photoresistors and circuit (Table S3): 1.2 BL/s
  - {payload_mass_kg: 2.5e-3, speed_bl_s: 0.4}    # "decreases to 0.4 BL/s with a 2.5 g payload"
# "The linear velocity decreases as the payload increases": the speed must fall over these and the above.
monotone_payloads_kg: [0.5e-3, 1.0e-3, 2.0e-3]
# "the resonance frequencies ... with payloads from 0 to 2.5 grams ... between 380 to 420 Hz": the arch's
# loaded resonance (RobotParams.loaded_resonance_hz) over the payloads above must stay inside this range.
resonance_range_hz: [380.0, 420.0]
# Table S2: the robots are driven at resonance, so with the board's payload the speed against drive frequency
# peaks there: at these ratios of the loaded resonance it must stay below the speed at it.
frequency_peak: {payload_mass_kg: 1.66e-3, ratios: [0.6, 0.75, 1.25, 1.5]}
# As for the tethered robot (config/targets/table_s4.yaml, docs/model.md "Vertical motion").
limits: {arch_stroke_mm: 2.0, hop_height_mm: 0.5}
# The gait must not depend on the time step: this robot hops every drive cycle, and at some parameters the step
# selects between gait attractors (docs/model.md "Time step"); each payload point is run again at this step.
step_check: {dt_s: 2.5e-6}
# ... nor be chaotic: with the drive force changed by 1e-9 and 2e-9 (relative) a periodic gait keeps its speed; the
# preset fitted without this moved by up to 95 % (docs/model.md "The hopping robot: chaos").
perturbation_check: {relative: 1.0e-9, copies: 2}
seconds: 2.0            # simulated per point (820 drive periods); the first quarter is discarded as transient
# Robot preset fields to fit, with bounds. Other fields keep the --robot preset's values; the ground is the
# tethered fit's paper (the same PI pads).
parameters:
  actuator_coefficient_n_per_v: [-2.0e-3, -5.0e-6]  # negative, as the tethered robot; the 24 x 22 mm body on
                                                     # its stiffer (400 Hz) spring may need more force
  damping_ratio: [0.03, 0.5]
  arch_rest_height_m: [0.002, 0.009]   # below the 12 mm half length
  leg_height_m: [0.0005, 0.004]        # folded PI legs, a few mm at most
  payload_coupling: [0.0, 1.0]         # 0: the payload loads the legs only; 1: it rides the arch
  resonance_hz: [380.0, 420.0]         # the unloaded body's resonance (Fig. S15B at 0 g)
  pad_forward_m: [0.004, 0.011]        # unknown: the pads' distance ahead of the CG on the 24 mm body
  pad_lateral_m: [0.003, 0.010]        # unknown: the pads' half spacing on the 22 mm wide body
  rear_forward_m: [0.005, 0.012]       # unknown: the rear feet's distance behind the CG
  rear_lateral_m: [0.004, 0.011]       # unknown: the rear feet's half spacing
