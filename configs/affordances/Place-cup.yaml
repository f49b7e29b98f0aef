# Place-cup: cup resting on the table top.
pair: Place-cup
category: Place
query: cup
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
