# Hang-pitcher: pitcher handle threaded on the bar.
pair: Hang-pitcher
category: Hang
query: pitcher
scene: hanging-rack
pose:
  rotate: [0, 0, 90]
  anchor: [0, 0.0705, 0.12]
  target: [0, 0, 1.235]
  drop: true
  gap: 0.001
tolerance: 0.005
