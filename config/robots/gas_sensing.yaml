# The gas-sensing robot of Section 7 / Fig. S14 (Table S2 sample #8): the tethered robot (same PVDF/PET body,
# same PI pads, so every fitted field of config/robots/tethered.yaml) carrying the MiCS-5524 gas sensor on a
# flexible PET holder under the body. SI units. Loaded by robot_sim.presets; drive it at its 111 Hz resonance.
inherits: tethered
payload_mass_kg: 195.0e-6       # Table S2: 260 +- 5 mg with the 180 mg sensor; the 65 mg body leaves 15 mg of holder and adhesive
payload_offset_m: 0.0           # the holder is glued under the middle of the body (Section 7, Fig. S14B)
# The payload's share of the arch's vertical motion (docs/model.md "Payload"), from the measured resonance: the
# body's kb (65 mg at 160 Hz, the tethered preset: 65.7 N/m) resonates at 111 Hz (Table S2) with a moving mass
# kb / (2 pi 111 Hz)^2 = 135.1 mg = 65 mg + phi^2 195 mg, so phi = 0.599. Not fitted: derived.
payload_coupling: 0.5993756276617584
