# The gas-leak demonstration of Fig. S14 (Section 7) as a turbulent filament plume (robot_sim.filament_plume,
# Farrell et al. 2002 as GADEN uses it). SI units, world frame = odom (the robot starts at the origin facing +x).
# The same layout as config/worlds/gas_leak.yaml (the closed-form plume the leak estimator fits); this world
# does not assume that plume: gas arrives in patches, and readings at one spot swing.
#
# Every number is marked with its source or as an assumption. The paper gives the pipe's diameter (48 mm), one
# sealed end, a fan at the other, a small hole, ethanol, and nothing else (no dimensions of the layout, no
# speeds, no leak rate): everything else is chosen at the robot's scale and would be measured in a real lab.
model: filaments
seed: 1                           # the realization (gas_sensor_node's world_seed overrides it)
pipe:                             # an obstacle for the filaments (and drawn on the survey map)
  axis_start_m: [-0.05, -0.060]   # sealed end (assumed position; the layout is not in the paper)
  axis_end_m: [0.25, -0.060]      # open end, the fan beyond it (assumed)
  radius_m: 0.024                 # the paper: "a 48 mm in diameter tube" (Section 7); lies on the table
sources:
  - name: pipe hole
    position_m: [0.085, -0.036, 0.024]  # on the pipe's side facing the spots, at mid height (assumed)
    emission_m3_per_s: 3.0e-8     # ~0.03 mL/s of ethanol vapour (assumed; as config/worlds/gas_leak.yaml)
    start_s: null                 # open since before the survey (the world spins up first, filaments.spinup_s)
wind:
  mean_velocity_m_per_s: [0.02, 0.0]  # the fan draws air along the pipe towards its open end (assumed, as gas_leak.yaml)
  meander:                        # coloured noise in the large-scale wind, as Farrell et al. 2002 (here first order: Ornstein-Uhlenbeck)
    direction_std_deg: 35.0       # assumed: weak, wandering indoor air near a small fan
    speed_std_fraction: 0.3       # assumed: gusts of +-30 % of the mean
    correlation_s: 8.0            # assumed: swings lasting several seconds, about the sensor's T90
filaments:
  release_rate_hz: 20.0           # assumed (GADEN's default is 100/s, pompy's example 10/s); at 0.02 m/s the
                                  # filaments leave 1 mm apart, about one initial sigma, so the plume is continuous
  initial_sigma_m: 0.001          # about the radius of a small leak hole (assumed: a 2 mm hole)
  molecular_diffusivity_m2_per_s: 1.2e-5  # ethanol vapour in air near 25 C (handbook value, ~0.12 cm^2/s)
  relative_diffusivity_m2_per_s: 1.0e-5   # filament growth by eddies smaller than a filament (assumed: small,
                                  # so filaments stay compact and the readings patchy)
  centre_diffusivity_m2_per_s: 4.0e-4     # random walk of filament centres (assumed); with the two above,
                                  # 4.2e-4 m^2/s, under half the closed-form world's eddy diffusivity; the meander
                                  # adds about as much again across the wind
  time_step_s: 0.05               # integration step (a filament moves 1 mm per step at the mean wind)
  spinup_s: 60.0                  # the leak runs this long before t = 0 so the plume is developed
domain:                           # filaments leaving this box are dropped (well beyond the survey's spots)
  x_m: [-0.15, 0.45]
  y_m: [-0.20, 0.30]
  z_max_m: 0.20
floor: true                       # the table reflects gas
background_ppm: 0.0
