name: human-sitting
roles: ["query"]
description: "Seated adult: thighs level at seat height, feet on the floor, hands on the knees."
dimensions: [0.53, 0.78, 1.31]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  color: [200, 160, 130]
  shape: {"union": [{"sphere": {"radius": 0.11, "center": [0, -0.04, 1.2]}}, {"capsule": {"a": [0, -0.04, 1.05], "b": [0, -0.04, 1.12], "radius": 0.05}}, {"box": {"size": [0.36, 0.22, 0.5], "center": [0, -0.04, 0.8], "round": 0.08}}, {"box": {"size": [0.36, 0.3, 0.2], "center": [0, 0.02, 0.55], "round": 0.07}}, {"capsule": {"a": [0.1, 0, 0.5], "b": [0.1, 0.42, 0.5], "radius": 0.075}}, {"capsule": {"a": [-0.1, 0, 0.5], "b": [-0.1, 0.42, 0.5], "radius": 0.075}}, {"capsule": {"a": [0.1, 0.42, 0.5], "b": [0.1, 0.45, 0.08], "radius": 0.055}}, {"capsule": {"a": [-0.1, 0.42, 0.5], "b": [-0.1, 0.45, 0.08], "radius": 0.055}}, {"capsule": {"a": [0.1, 0.43, 0.04], "b": [0.1, 0.6, 0.04], "radius": 0.04}}, {"capsule": {"a": [-0.1, 0.43, 0.04], "b": [-0.1, 0.6, 0.04], "radius": 0.04}}, {"capsule": {"a": [0.2, -0.04, 1.0], "b": [0.22, 0.05, 0.75], "radius": 0.045}}, {"capsule": {"a": [-0.2, -0.04, 1.0], "b": [-0.22, 0.05, 0.75], "radius": 0.045}}, {"capsule": {"a": [0.22, 0.05, 0.75], "b": [0.18, 0.3, 0.62], "radius": 0.04}}, {"capsule": {"a": [-0.22, 0.05, 0.75], "b": [-0.18, 0.3, 0.62], "radius": 0.04}}]}
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/Reallusion.sh3f
  path: reallusion/sitMale02/sitMale02.obj
  up: y
  # Turned 180 degrees about its up axis: the catalogue's model faces -Y once +Z is up, the procedural
  # model (and the Sit pair's anchor under the buttocks) faces +Y.
  rotation: [-1, 0, 0, 0, 1, 0, 0, 0, -1]
  size: [0.6260, 0.9510, 1.4450]
  licence: CC-BY-3.0
  creator: "Reallusion (Sitting male, Sweet Home 3D catalogue Reallusion.sh3f)"
