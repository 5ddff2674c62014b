# The untethered robot of Section 8 (Figs. S15-S16). SI units. Loaded by robot_sim.presets.
# Geometry as the tethered robot except where Section 8 differs; unknowns carry a reason each.
body_length_m: 0.024            # 24 x 22 mm body (Section 8)
body_width_m: 0.022
mass_kg: 65.0e-6                # the resonating PVDF/PET body, as the tethered robot's (Section 8: 240 mg robot = the body + 175 mg)
frame_mass_kg: 175.0e-6         # Section 8: the PI supporting frames and front structure ("2.7 times (175 mg) additional weight"); they carry the payload on the legs
payload_mass_kg: 1.66e-3        # battery, photoresistors and circuit (Table S3 total 1660 mg)
payload_offset_m: 0.006         # "mounted 6 mm from the center of the robot and close to the head" (Fig. S15B)
payload_coupling: 0.05            # start of the fit: the payload mostly on the legs
resonance_hz: 400.0             # the unloaded body's (kb = mass (2 pi f)^2); Fig. S15B: 380-420 Hz for payloads 0-2.5 g
damping_ratio: 0.1              # start of the fit
actuator_coefficient_n_per_v: -3.0e-4  # start of the fit
arch_rest_height_m: 0.005       # start of the fit
arch_half_length_m: 0.012       # half of the 24 mm body length
leg_height_m: 0.002             # unknown: as the tethered robot
pad_forward_m: 0.008            # unknown: pads near the head of the shorter body
pad_lateral_m: 0.006            # unknown: the wider body spreads the pads
rear_forward_m: 0.010           # unknown: near the tail of the 24 mm body
rear_lateral_m: 0.011           # unknown: outer points at the 22 mm width
pad_radius_m: 0.0016            # unknown: as the tethered robot
pad_dielectric_thickness_m: 25.0e-6  # unknown: as the tethered robot
pad_relative_permittivity: 3.4  # polyimide
