"""The humanoid: its description file, the MultibodyPlant built from it, and its poses."""
