# Place-coat-hanger: coat-hanger resting on the table top.
pair: Place-coat-hanger
category: Place
query: coat-hanger
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
