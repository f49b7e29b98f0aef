# Hang-umbrella: umbrella J-handle over the bar.
pair: Hang-umbrella
category: Hang
query: umbrella
scene: hanging-rack
pose:
  rotate: [0, 0, 90]
  anchor: [0, 0.0115, 0.85]
  target: [0, 0, 1.235]
  drop: true
  gap: 0.001
tolerance: 0.005
