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
# The bar makes this Hang: a third of the keypoints come from the IBS around it where the object
# hangs (the real rack's bar: 1.224-1.249 m, along X).
focus:
  center: [0, 0, 1.2365]
  radius: 0.08
  share: 0.3
