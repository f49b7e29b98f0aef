# Place-pudding-box: pudding-box resting on the table top.
pair: Place-pudding-box
category: Place
query: pudding-box
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
