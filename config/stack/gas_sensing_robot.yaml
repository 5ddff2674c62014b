# The gas-sensing robot of the Fig. S14 survey (Table S2 sample #8, config/robots/gas_sensing.yaml) for a whole
# stack: the simulator runs it and the controller maps cmd_vel through its own calibration table
# (config/calibration/gas_sensing_paper_111.yaml) at its 111 Hz resonance. scripts/gas_survey_sim.sh and
# scripts/demo.sh pass this file after each node's own; nodes without these parameters ignore it.
/**/sim_node:
  ros__parameters:
    robot: gas_sensing
/**/controller_node:
  ros__parameters:
    robot: gas_sensing
    frequency: 111.0
