# Place-big-box: big-box resting on the table top.
pair: Place-big-box
category: Place
query: big-box
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
