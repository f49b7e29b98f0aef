# Hang-hat: hat brim resting on the bar.
pair: Hang-hat
category: Hang
query: hat
scene: hanging-rack
pose:
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
