name: sink-with-tap
roles: ["scene"]
description: "Sink cabinet with a 20 cm deep basin and a tall tap whose outlet points down over the basin centre."
dimensions: [0.6, 0.6, 1.172]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [220, 220, 225]
  shape: {"union": [{"difference": [{"box": {"size": [0.6, 0.6, 0.85], "center": [0, 0, 0.425]}}, {"box": {"size": [0.45, 0.36, 0.4], "center": [0, 0.03, 0.85]}}]}, {"cylinder": {"radius": 0.015, "height": 0.32, "center": [0, -0.25, 1.01]}}, {"capsule": {"a": [0, -0.25, 1.16], "b": [0, 0.03, 1.16], "radius": 0.012}}, {"capsule": {"a": [0, 0.03, 1.16], "b": [0, 0.03, 1.14], "radius": 0.012}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/sinkCabinet/sinkCabinet.obj
  up: y
  size: [0.6000, 0.6120, 1.2120]
  licence: CC0-1.0
  creator: "Vladoffsky (Sink cabinet, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
