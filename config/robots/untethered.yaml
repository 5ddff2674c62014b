# The untethered robot of Section 8 (Figs. S15-S16). SI units. Loaded by robot_sim.presets.
# Geometry as the tethered robot except where Section 8 differs; unknowns carry a reason each.
body_length_m: 0.024            # 24 x 22 mm body (Section 8)
body_width_m: 0.022
mass_kg: 65.0e-6                # the resonating PVDF/PET body, as the tethered robot's (Section 8: 240 mg robot = the body + 175 mg)
frame_mass_kg: 175.0e-6         # Section 8: the PI supporting frames and front structure ("2.7 times (175 mg) additional weight"); they carry the payload on the legs
payload_mass_kg: 1.66e-3        # battery, photoresistors and circuit (Table S3 total 1660 mg)
payload_offset_m: 0.006         # "mounted 6 mm from the center of the robot and close to the head" (Fig. S15B)
payload_coupling: 0.001564038359956625  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md): the payload moves 0.16 % of the arch, i.e. it rides the frames on the legs
resonance_hz: 410.78838146417604  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the unloaded body's (kb = mass (2 pi f)^2); loaded 410.8 Hz over 0-2.5 g (Fig. S15B: 380-420 Hz)
damping_ratio: 0.2696235413842833  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the laminate with the frames glued on, more damped than the bare tethered body
actuator_coefficient_n_per_v: -0.00011463120625088778  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); negative as the tethered robot; 28.7 mN at 250 V on its 433 N/m body
arch_rest_height_m: 0.008926928327615697  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); below the 12 mm half length
arch_half_length_m: 0.012       # half of the 24 mm body length
leg_height_m: 0.0018411058934144438  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); folded PI legs
pad_forward_m: 0.0073913649630930845  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the pads 7.4 mm ahead of the CG on the 24 mm body
pad_lateral_m: 0.006            # unknown: the wider body spreads the pads
rear_forward_m: 0.010           # unknown: near the tail of the 24 mm body
rear_lateral_m: 0.011           # unknown: outer points at the 22 mm width
pad_radius_m: 0.0016            # unknown: as the tethered robot
pad_dielectric_thickness_m: 25.0e-6  # unknown: as the tethered robot
pad_relative_permittivity: 3.4  # polyimide
