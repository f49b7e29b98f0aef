name: mug
roles: [query]
description: Coffee mug, hollow with a handle (the mujoco sample mug's size).
dimensions: [0.1232, 0.0894, 0.0719]
licence: CC0-1.0
attribution: procedural model, this project
procedural:
  voxel: 0.0008
  color: [235, 235, 225]
  shape:
    difference:
      - union:
          - cylinder: {radius: 0.0447, height: 0.0719, center: [0, 0, 0.03595]}
          - torus: {major: 0.0275, minor: 0.0055, center: [0.0447, 0, 0.036], rotate: [90, 0, 0]}
      - cylinder: {radius: 0.0412, height: 0.0719, center: [0, 0, 0.04195]}
real:
  package: libmujoco-samples
  path: /usr/share/mujoco/model/mug/mug.obj
  up: y
  size: [0.1232, 0.0894, 0.0719]
  licence: Apache-2.0
  creator: "MuJoCo sample model (mug), DeepMind"
