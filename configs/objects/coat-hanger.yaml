name: coat-hanger
roles: ["query"]
description: "Wire coat-hanger with a hook."
dimensions: [0.408, 0.008, 0.228]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.001
  color: [180, 180, 190]
  shape: {"union": [{"capsule": {"a": [-0.2, 0, 0], "b": [0.2, 0, 0], "radius": 0.004}}, {"capsule": {"a": [-0.2, 0, 0], "b": [0, 0, 0.15], "radius": 0.004}}, {"capsule": {"a": [0.2, 0, 0], "b": [0, 0, 0.15], "radius": 0.004}}, {"capsule": {"a": [0, 0, 0.15], "b": [0, 0, 0.195], "radius": 0.004}}, {"intersection": [{"torus": {"major": 0.025, "minor": 0.004, "center": [0.025, 0, 0.195], "rotate": [90, 0, 0]}}, {"box": {"size": [0.07, 0.02, 0.04], "center": [0.025, 0, 0.215]}}]}, {"capsule": {"a": [0.05, 0, 0.195], "b": [0.05, 0, 0.185], "radius": 0.004}}]}
