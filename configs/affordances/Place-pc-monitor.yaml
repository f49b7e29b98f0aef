# Place-pc-monitor: pc-monitor resting on the table top.
pair: Place-pc-monitor
category: Place
query: pc-monitor
scene: wood-table
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
