# Hang-coat-hanger: coat-hanger hook over the bar, wire plane across it.
pair: Hang-coat-hanger
category: Hang
query: coat-hanger
scene: hanging-rack
pose:
  rotate: [0, 0, 90]
  anchor: [0, 0.025, 0.199]
  target: [0, 0, 1.235]
  drop: true
  gap: 0.001
tolerance: 0.005
