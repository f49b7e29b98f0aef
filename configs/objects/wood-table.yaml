name: wood-table
roles: ["scene"]
description: "Wooden table: top and four legs."
dimensions: [1.6, 0.9, 0.74]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [150, 100, 60]
  shape: {"union": [{"box": {"size": [1.6, 0.9, 0.04], "center": [0, 0, 0.72]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [-0.74, -0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [-0.74, 0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [0.74, -0.39, 0.35]}}, {"box": {"size": [0.07, 0.07, 0.7], "center": [0.74, 0.39, 0.35]}}]}
# No real model: the catalogue's trestle table (BlendSwap-CC-0 table, 235 x 100 x 73.9 cm) has a
# top of two planks whose seam runs under the Place pairs' target, the table's centre. Trained on
# it, Place-mug learns the seam and scores at 4 of the demo's 2249 test points (against 386 with
# this top), as the scanned scenes' tops have no seam.
