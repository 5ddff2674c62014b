"""Simulation of the footpad robot: the dynamics of the paper's Section 6, gait measurement, the gas plume world."""
