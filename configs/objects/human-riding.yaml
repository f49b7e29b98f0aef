name: human-riding
roles: ["query"]
description: "Adult riding astride: knees apart and forward, leaning forward, hands reaching the handlebar."
dimensions: [0.75, 0.86, 1.31]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 160, 130]
  shape: {"union": [{"sphere": {"radius": 0.11, "center": [0, 0.3, 1.2]}}, {"capsule": {"a": [0, 0.2, 1.05], "b": [0, 0.27, 1.13], "radius": 0.05}}, {"box": {"size": [0.36, 0.22, 0.5], "center": [0, 0.1, 0.82], "round": 0.08, "rotate": [-25, 0, 0]}}, {"box": {"size": [0.36, 0.3, 0.2], "center": [0, -0.05, 0.55], "round": 0.07}}, {"capsule": {"a": [0.17, -0.05, 0.5], "b": [0.3, 0.35, 0.42], "radius": 0.075}}, {"capsule": {"a": [-0.17, -0.05, 0.5], "b": [-0.3, 0.35, 0.42], "radius": 0.075}}, {"capsule": {"a": [0.3, 0.35, 0.42], "b": [0.28, 0.2, 0.08], "radius": 0.055}}, {"capsule": {"a": [-0.3, 0.35, 0.42], "b": [-0.28, 0.2, 0.08], "radius": 0.055}}, {"capsule": {"a": [0.28, 0.18, 0.04], "b": [0.28, 0.36, 0.04], "radius": 0.04}}, {"capsule": {"a": [-0.28, 0.18, 0.04], "b": [-0.28, 0.36, 0.04], "radius": 0.04}}, {"capsule": {"a": [0.2, 0.16, 1.02], "b": [0.26, 0.4, 0.92], "radius": 0.045}}, {"capsule": {"a": [-0.2, 0.16, 1.02], "b": [-0.26, 0.4, 0.92], "radius": 0.045}}, {"capsule": {"a": [0.26, 0.4, 0.92], "b": [0.3, 0.62, 0.88], "radius": 0.04}}, {"capsule": {"a": [-0.26, 0.4, 0.92], "b": [-0.3, 0.62, 0.88], "radius": 0.04}}]}
