# Place-frying-pan: frying-pan resting on the table top.
pair: Place-frying-pan
category: Place
query: frying-pan
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
