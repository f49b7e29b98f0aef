# Place-tea-pot: tea-pot resting on the table top.
pair: Place-tea-pot
category: Place
query: tea-pot
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
