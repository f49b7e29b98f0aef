name: mustard-bottle
roles: ["query"]
description: "Mustard squeeze bottle with a conical cap."
dimensions: [0.096, 0.058, 0.19]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [240, 200, 30]
  shape: {"union": [{"box": {"size": [0.096, 0.058, 0.16], "center": [0, 0, 0.08], "round": 0.012}}, {"cone": {"radius_bottom": 0.02, "radius_top": 0.006, "height": 0.03, "center": [0, 0, 0.175]}}]}
