# Place-tv-remote: tv-remote resting on the table top.
pair: Place-tv-remote
category: Place
query: tv-remote
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
