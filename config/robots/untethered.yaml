# The untethered robot of Section 8 (Figs. S15-S16). SI units. Loaded by robot_sim.presets.
# Geometry as the tethered robot except where Section 8 differs; unknowns carry a reason each.
body_length_m: 0.024            # 24 x 22 mm body (Section 8)
body_width_m: 0.022
mass_kg: 65.0e-6                # the resonating PVDF/PET body, as the tethered robot's (Section 8: 240 mg robot = the body + 175 mg)
frame_mass_kg: 175.0e-6         # Section 8: the PI supporting frames and front structure ("2.7 times (175 mg) additional weight"); they carry the payload on the legs
payload_mass_kg: 1.66e-3        # battery, photoresistors and circuit (Table S3 total 1660 mg)
payload_offset_m: 0.006         # "mounted 6 mm from the center of the robot and close to the head" (Fig. S15B)
payload_coupling: 0.004136945681094327  # fitted to Fig. S15B / Section 8 (fit_model, config/targets/untethered_s15.yaml, docs/model.md): the payload moves 0.4 % of the arch, i.e. it rides the frames on the legs
resonance_hz: 404.6358952288475  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the unloaded body's (kb = mass (2 pi f)^2); loaded 404.5-404.6 Hz over 0-2.5 g (Fig. S15B: 380-420 Hz)
damping_ratio: 0.4593258321112119  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the laminate with the frames glued on, far more damped than the bare tethered body
actuator_coefficient_n_per_v: -8.150608054960715e-05  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); negative as the tethered robot; 20.4 mN at 250 V on its 420 N/m body
arch_rest_height_m: 0.008671867542356968  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); below the 12 mm half length
arch_half_length_m: 0.012       # half of the 24 mm body length
leg_height_m: 0.003164364858790073  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); folded PI legs
pad_forward_m: 0.005805441438028123  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the pads 5.8 mm ahead of the CG on the 24 mm body
pad_lateral_m: 0.003992097284127541  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the pads 8 mm apart
rear_forward_m: 0.009980835715694874  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); 10 mm behind the CG, near the tail of the 24 mm body
rear_lateral_m: 0.005147240594667971  # fitted (fit_model, config/targets/untethered_s15.yaml, docs/model.md); the rear points 10.3 mm apart on the 22 mm width
pad_radius_m: 0.0016            # unknown: as the tethered robot
pad_dielectric_thickness_m: 25.0e-6  # unknown: as the tethered robot
pad_relative_permittivity: 3.4  # polyimide
