# Table S2 sample #5, made to study the footpad position: the tethered robot (config/robots/tethered.yaml,
# every fitted field) with its pads at x = 12.5 mm beside the centre line and y = 9.66 mm ahead of the CG
# (interpretation 12 of docs/model.md), its weight and its resonance. SI units. Loaded by robot_sim.presets;
# drive it at its 113.0 Hz resonance: gait --robot sample5 --freq 113.0 ...
inherits: tethered
mass_kg: 75.0e-6                 # Table S2: 75 +- 5 mg
pad_lateral_m: 0.0125            # Table S2 structure parameter x
pad_forward_m: 0.00966            # Table S2 structure parameter y
resonance_hz: 113.0              # Table S2 ("structural changes ... reduction of resonance frequencies")
