# Place-crackers-box: crackers-box resting on the table top.
pair: Place-crackers-box
category: Place
query: crackers-box
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
