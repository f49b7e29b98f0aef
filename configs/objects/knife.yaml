name: knife
roles: ["query"]
description: "Kitchen knife lying flat."
dimensions: [0.018, 0.208, 0.012]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0005
  color: [40, 40, 40]
  shape: {"union": [{"box": {"size": [0.018, 0.09, 0.012], "center": [0, -0.059, 0.006]}}, {"box": {"size": [0.018, 0.118, 0.002], "center": [0, 0.045, 0.001]}}]}
