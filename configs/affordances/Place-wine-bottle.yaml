# Place-wine-bottle: wine-bottle resting on the table top.
pair: Place-wine-bottle
category: Place
query: wine-bottle
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
