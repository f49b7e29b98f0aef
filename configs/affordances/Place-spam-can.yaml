# Place-spam-can: spam-can resting on the table top.
pair: Place-spam-can
category: Place
query: spam-can
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
