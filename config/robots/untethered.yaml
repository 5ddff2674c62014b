# The untethered robot of Section 8 (Figs. S15-S16). SI units. Loaded by robot_sim.presets.
# Geometry as the tethered robot except where Section 8 differs; unknowns carry a reason each.
body_length_m: 0.024            # 24 x 22 mm body (Section 8)
body_width_m: 0.022
mass_kg: 240.0e-6               # 240 mg robot without payload (Section 8)
payload_mass_kg: 1.66e-3        # battery, photoresistors and circuit (Table S3 total 1660 mg)
payload_offset_m: 0.006         # "mounted 6 mm from the center of the robot and close to the head" (Fig. S15B)
resonance_hz: 400.0             # Fig. S15B: 380-420 Hz for payloads 0-2.5 g, so kb scales with the carried mass
damping_ratio: 0.2              # unknown: as the tethered robot (same body laminate)
actuator_coefficient_n_per_v: -1.5e-4  # unknown pe: the tethered robot's pre-fit value (same PVDF laminate); not fitted
arch_rest_height_m: 0.004       # unknown: as the tethered robot
arch_half_length_m: 0.012       # half of the 24 mm body length
leg_height_m: 0.002             # unknown: as the tethered robot
pad_forward_m: 0.008            # unknown: pads near the head of the shorter body
pad_lateral_m: 0.006            # unknown: the wider body spreads the pads
rear_forward_m: 0.010           # unknown: near the tail of the 24 mm body
rear_lateral_m: 0.011           # unknown: outer points at the 22 mm width
pad_radius_m: 0.0016            # unknown: as the tethered robot
pad_dielectric_thickness_m: 25.0e-6  # unknown: as the tethered robot
pad_relative_permittivity: 3.4  # polyimide
