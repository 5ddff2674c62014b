# Table S2 sample #7, made to study the footpad position: the tethered robot (config/robots/tethered.yaml,
# every fitted field) with its pads at x = 4.0 mm beside the centre line and y = 5.0 mm ahead of the CG
# (interpretation 12 of docs/model.md), its weight and its resonance. SI units. Loaded by robot_sim.presets;
# drive it at its 127.0 Hz resonance: gait --robot sample7 --freq 127.0 ...
inherits: tethered
mass_kg: 70.0e-6                 # Table S2: 70 +- 5 mg
pad_lateral_m: 0.004            # Table S2 structure parameter x
pad_forward_m: 0.005            # Table S2 structure parameter y
resonance_hz: 127.0              # Table S2 ("structural changes ... reduction of resonance frequencies")
