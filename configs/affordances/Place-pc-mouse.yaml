# Place-pc-mouse: pc-mouse resting on the table top.
pair: Place-pc-mouse
category: Place
query: pc-mouse
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
