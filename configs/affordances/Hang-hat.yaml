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
# A hat hangs on the clothes rail by its brim, the rail under the crown: it touches only in its
# lowest tenth (the Hang rule, contact in the upper half, is for hooks and handles).
contact_heights: [0, 0.1]
# The bar makes this Hang: a third of the keypoints come from the IBS around it where the object
# hangs (the real rack's bar: 1.224-1.249 m, along X).
focus:
  center: [0, 0, 1.2365]
  radius: 0.08
  share: 0.3
