name: sink-with-tap
roles: ["scene"]
description: "Sink cabinet with a basin and a tall tap whose outlet points down over the basin centre."
dimensions: [0.6, 0.6, 1.152]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [220, 220, 225]
  shape: {"union": [{"difference": [{"box": {"size": [0.6, 0.6, 0.85], "center": [0, 0, 0.425]}}, {"box": {"size": [0.45, 0.36, 0.18], "center": [0, 0.03, 0.85]}}]}, {"cylinder": {"radius": 0.015, "height": 0.3, "center": [0, -0.25, 1.0]}}, {"capsule": {"a": [0, -0.25, 1.14], "b": [0, 0.03, 1.14], "radius": 0.012}}, {"capsule": {"a": [0, 0.03, 1.14], "b": [0, 0.03, 1.12], "radius": 0.012}}]}
