# Place-pot: pot resting on the table top.
pair: Place-pot
category: Place
query: pot
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
