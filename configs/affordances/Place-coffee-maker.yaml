# Place-coffee-maker: coffee-maker resting on the table top.
pair: Place-coffee-maker
category: Place
query: coffee-maker
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
