# Sit-human-sitting: human-sitting seated on the stool (the anchor under the buttocks; the feet reach the floor).
pair: Sit-human-sitting
category: Sit
query: human-sitting
scene: stool
pose:
  anchor: [0, -0.2]
  target: [0, 0]
  drop: true
  gap: 0.001
tolerance: 0.005
# Sitting is the seat at a seated person's height above the floor the feet rest on: trained with
# that floor (the stool's lowest point, under the person), so that the feet's keypoints end on it
# and a seat too high or low for the feet to reach scores less. Without it a scanned room's floor
# under the feet disagreed with every training vector there (not in the paper).
floor: true
