# The gas-leak demonstration of Fig. S14 (Section 7) as a plume world for robot_sim.plume. SI units, world
# frame = odom (x forward from where the robot starts, y left, z up; the robot starts at the origin facing +x).
#
# Set-up of the paper: a 48 mm tube of Lego bricks, one end sealed, a fan at the open end, ethanol leaking
# from a small hole in the tube. The paper gives no dimensions of the layout, speeds or leak rates: every number
# below is an assumption chosen to match that description at the robot's scale. Steady state: the leak has been
# open long enough for the plume to settle (a source may take `start_s` to be switched on at that time instead).
#
# Layout (top view):       y
#   spots (config/routes/gas_leak_grid.yaml): x 0.05..0.15, y 0..0.10, 0.05 m apart, left of the robot's start
#   pipe axis at y = -0.060, z = 0.024 (radius 0.024, lying on the table), sealed at x = -0.05, open at x = 0.25
#   hole on the pipe's side that faces the spots, at x = 0.085; fan beyond the open end draws air along +x
pipe:  # not used by the model; drawn on the survey map
  axis_start_m: [-0.05, -0.060]
  axis_end_m: [0.25, -0.060]
  radius_m: 0.024
sources:
  - name: pipe hole
    position_m: [0.085, -0.036, 0.024]
    emission_m3_per_s: 3.0e-8     # ~0.03 mL/s of ethanol vapour (assumed)
    start_s: null                 # steady state
flow:                             # the fan
  velocity_m_per_s: [0.02, 0.0]   # along the pipe, towards its open end (assumed)
  diffusivity_m2_per_s: 1.0e-3    # turbulent (eddy) diffusivity near a small fan (assumed; molecular: 1.2e-5)
walls:                            # the pipe's side, as a reflecting plane parallel to the flow
  - point_m: [0.0, -0.036]
    direction: [1.0, 0.0]
floor: true                       # the table reflects gas
background_ppm: 0.0
