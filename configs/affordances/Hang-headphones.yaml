# Hang-headphones: headphones headband over the bar, ear cups either side.
pair: Hang-headphones
category: Hang
query: headphones
scene: hanging-rack
pose:
  rotate: [0, 0, 90]
  anchor: [0, 0]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
