"""The simulated tabletop: object catalogue, procedural meshes, scene sampling, pybullet world and camera."""
