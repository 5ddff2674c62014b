# The 3 x 3 survey grid of Fig. S14A in the odom frame [m], in the order the robot visits it (a serpentine).
# The robot starts at the origin facing +x; config/worlds/gas_leak.yaml places the pipe and its leak.
frame_id: odom
world: gas_leak                   # config/worlds/<name>.yaml: the surroundings the leak estimate assumes
spacing_m: 0.05
spots:
  - [0.05, 0.00]
  - [0.10, 0.00]
  - [0.15, 0.00]
  - [0.15, 0.05]
  - [0.10, 0.05]
  - [0.05, 0.05]
  - [0.05, 0.10]
  - [0.10, 0.10]
  - [0.15, 0.10]
