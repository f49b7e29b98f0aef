# Hang-cap: cap crown resting on the bar.
pair: Hang-cap
category: Hang
query: cap
scene: hanging-rack
pose:
  anchor: [0, -0.0375]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
