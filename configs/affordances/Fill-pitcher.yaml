# Fill-pitcher: pitcher standing on the basin floor, mouth under the tap outlet.
pair: Fill-pitcher
category: Fill
query: pitcher
scene: sink-with-tap
pose:
  anchor: [0, 0, 0]
  target: [0, 0.03, 0.66]
  drop: true
  gap: 0.001
tolerance: 0.005
# The tap's outlet makes this Fill and not Place, but it is 40 cm above a cup's rim and the basin's
# edges are nearer: without a focus every keypoint lies on the basin floor. Trained with the water
# stream down to the opening as part of the query, so that its IBS reaches the outlet, and half of
# the keypoints drawn from the IBS whose provenance vectors end at the outlet. The stream starts
# 8 cm below the outlet (1.12 m): keypoints at a stream that touched it would have provenance
# vectors of millimetres, matched only by a test point within a centimetre of the training place.
focus:
  center: [0, 0.03, 1.12]
  radius: 0.03
  share: 0.5
  stream:
    top: [0, 0.03, 1.04]
    radius: 0.006
