# Hang-cap: cap resting on the bar by the rim of its crown.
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
# A cap hangs on the clothes rail as on any rail: resting on it by the rim of its crown, the rail
# under the crown, so it touches only in its lowest tenth (the Hang rule, contact in the upper half,
# is for hooks and handles).
contact_heights: [0, 0.1]
# The bar makes this Hang: a third of the keypoints come from the IBS around it where the object
# hangs (the real rack's bar: 1.224-1.249 m, along X).
focus:
  center: [0, 0, 1.2365]
  radius: 0.08
  share: 0.3
  # It lies on the rail with free space under it, as a wall's top or a shelf's edge would not give:
  # a probe of that space (4 cm under the bar, 10 cm down) is part of the query at training, and a
  # fifth of the keypoints come from the IBS round it, looking up at the bar's underside.
  probe:
    top: [0, 0.002, 1.184]
    length: 0.1
    radius: 0.01
    share: 0.3
