# Place-pc-case: pc-case resting on the table top.
pair: Place-pc-case
category: Place
query: pc-case
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
