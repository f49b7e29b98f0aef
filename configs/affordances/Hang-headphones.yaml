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
# The bar makes this Hang: a third of the keypoints come from the IBS around it where the object
# hangs (the real rack's bar: 1.224-1.249 m, along X).
focus:
  center: [0, 0, 1.2365]
  radius: 0.08
  share: 0.3
