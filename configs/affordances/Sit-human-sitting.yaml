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
