# Hang-saucepan: saucepan handle up, ring threaded on the bar.
pair: Hang-saucepan
category: Hang
query: saucepan
scene: hanging-rack
pose:
  rotate: [0, -90, 90]
  anchor: [0, -0.09, 0.166]
  target: [0, 0, 1.235]
  drop: true
  gap: 0.001
tolerance: 0.005
