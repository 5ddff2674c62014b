"""Plumbing shared by the footpad_robot nodes: where the package's files are, parameters, running a node."""
