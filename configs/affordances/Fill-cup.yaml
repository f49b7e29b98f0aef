# Fill-cup: cup standing on the basin floor, mouth under the tap outlet.
pair: Fill-cup
category: Fill
query: cup
scene: sink-with-tap
pose:
  anchor: [0, 0, 0]
  target: [0, 0.03, 0.66]
  drop: true
  gap: 0.001
tolerance: 0.005
