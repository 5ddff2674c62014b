# The tethered robot of the paper (samples #1-#4 of Table S2). SI units. Loaded by robot_sim.presets.
# Values marked "unknown" are not given in the paper; each carries the reason for its value.
body_length_m: 0.030            # 30 x 15 mm body (Section 8); BL = 30 mm in Table S4
body_width_m: 0.015
mass_kg: 65.0e-6                # Table S2 samples #1-#4 weigh 60-70 mg
frame_mass_kg: 0.0               # no frames: the whole body is the laminate
payload_mass_kg: 0.0
payload_offset_m: 0.0
payload_coupling: 1.0            # no payload (Table S2 samples #1-#4 carry none), so phi does not enter (docs/model.md "Payload")
resonance_hz: 160.0             # Table S2: 143-190 Hz; kb = m (2 pi f)^2 = 65.7 N/m (docs/model.md: not 1.4 N/m)
damping_ratio: 0.17349082311778802  # fitted to Table S4 with the hop bounded (fit_model, docs/model.md); unknown zeta of the laminate, a lightly damped polymer body
actuator_coefficient_n_per_v: -2.5105421671717313e-05  # fitted to Table S4 with the hop bounded (fit_model, docs/model.md); negative so bias<0 turns left; 6.2 mN at 250 V swings the arch 0.69 mm (Fig. S1F: <= ~2 mm)
arch_rest_height_m: 0.010729612757141982  # fitted to Table S4 with the hop bounded (fit_model, docs/model.md); unknown Arc_h0, the arched body below its 15 mm half length
arch_half_length_m: 0.015       # Arc_l = half of the 30 mm body length (symbol list)
leg_height_m: 0.0033726797850087  # fitted to Table S4 with the hop bounded (fit_model, docs/model.md); unknown Leg_z: folded PI legs of a few mm
pad_forward_m: 0.00966          # Table S2 structure parameter y = 9.66 mm, read as the pad's distance ahead of the CG
pad_lateral_m: 0.004            # Table S2 structure parameter x = 4 mm, read as each pad's offset from the centre line
rear_forward_m: 0.013           # unknown: rear legs near the tail of the 30 mm body, 13 mm behind the CG
rear_lateral_m: 0.0075          # unknown: "outside points of the rear leg" at the body's 15 mm width
pad_radius_m: 0.0016            # unknown: Fig. S12 simulates 0.8-4.8 mm; 1.6 mm is its best-agility middle
pad_dielectric_thickness_m: 25.0e-6  # unknown d: the common 25 um PI film over the pad electrode; the adhesion factor per substrate (fitted) scales A eps_r / d^2
pad_relative_permittivity: 3.4  # polyimide (the pads are PI film, Section 2)
