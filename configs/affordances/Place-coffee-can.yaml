# Place-coffee-can: coffee-can resting on the table top.
pair: Place-coffee-can
category: Place
query: coffee-can
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
