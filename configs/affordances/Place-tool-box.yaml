# Place-tool-box: tool-box resting on the table top.
pair: Place-tool-box
category: Place
query: tool-box
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
