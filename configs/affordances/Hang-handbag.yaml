# Hang-handbag: handbag handle loop threaded on the bar.
pair: Hang-handbag
category: Hang
query: handbag
scene: hanging-rack
pose:
  rotate: [0, 0, 90]
  anchor: [0, 0, 0.22]
  target: [0, 0, 1.235]
  drop: true
  gap: 0.001
tolerance: 0.005
