name: banana
roles: ["query"]
description: "Banana lying on its side."
dimensions: [0.216, 0.069, 0.036]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [230, 200, 50]
  shape: {"union": [{"capsule": {"a": [-0.09, 0.03, 0.018], "b": [-0.045, 0.005, 0.018], "radius": 0.018}}, {"capsule": {"a": [-0.045, 0.005, 0.018], "b": [0, -0.003, 0.018], "radius": 0.018}}, {"capsule": {"a": [0, -0.003, 0.018], "b": [0.045, 0.005, 0.018], "radius": 0.018}}, {"capsule": {"a": [0.045, 0.005, 0.018], "b": [0.09, 0.03, 0.018], "radius": 0.018}}]}
