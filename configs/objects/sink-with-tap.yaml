name: sink-with-tap
roles: ["scene"]
description: "Sink cabinet with a basin and a tap whose outlet points down into it."
dimensions: [0.6, 0.6, 1.095]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [220, 220, 225]
  shape: {"union": [{"difference": [{"box": {"size": [0.6, 0.6, 0.85], "center": [0, 0, 0.425]}}, {"box": {"size": [0.45, 0.36, 0.18], "center": [0, 0.03, 0.85]}}]}, {"cylinder": {"radius": 0.015, "height": 0.23, "center": [0, -0.22, 0.965]}}, {"capsule": {"a": [0, -0.22, 1.075], "b": [0, -0.06, 1.075], "radius": 0.012}}, {"capsule": {"a": [0, -0.06, 1.075], "b": [0, -0.06, 1.04], "radius": 0.012}}]}
