name: flower
roles: ["query"]
description: "Tulips in a vase."
dimensions: [0.15, 0.13, 0.385]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 60, 90]
  shape: {"union": [{"cone": {"radius_bottom": 0.04, "radius_top": 0.055, "height": 0.15, "center": [0, 0, 0.075]}}, {"capsule": {"a": [0, 0, 0.14], "b": [0.05, 0, 0.33], "radius": 0.004}}, {"capsule": {"a": [0, 0, 0.14], "b": [-0.05, 0, 0.31], "radius": 0.004}}, {"capsule": {"a": [0, 0, 0.14], "b": [0, 0.05, 0.34], "radius": 0.004}}, {"ellipsoid": {"radii": [0.025, 0.025, 0.035], "center": [0.05, 0, 0.33]}}, {"ellipsoid": {"radii": [0.025, 0.025, 0.035], "center": [-0.05, 0, 0.31]}}, {"ellipsoid": {"radii": [0.025, 0.025, 0.035], "center": [0, 0.05, 0.35]}}]}
