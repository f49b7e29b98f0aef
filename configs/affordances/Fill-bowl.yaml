# Fill-bowl: bowl standing on the basin floor, mouth under the tap outlet.
pair: Fill-bowl
category: Fill
query: bowl
scene: sink-with-tap
pose:
  anchor: [0, 0, 0]
  target: [0, 0.03, 0.66]
  drop: true
  gap: 0.001
tolerance: 0.005
# The reference point, about which the 8 orientations turn and which a test point must be, is the
# basin floor under the outlet's axis rather than the scene point nearest the query (somewhere under
# its base): each orientation keeps the opening under the stream.
reference: [0, 0.03, 0.65]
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
  # A tap is a thin outlet with free space round it; a stool's seat or a table over a bowl is as
  # high but broad, and with the focus alone scored within 0.02 of the tap. A probe of the free
  # space in front of the outlet (12 cm out, from 2 cm under the outlet 8 cm down) is part of the
  # query at training, and 30 % of the keypoints come from the IBS round it: most look down 17 cm
  # at the sink's top by the basin's front edge, some across at the outlet; under a seat as high
  # as the outlet they find the seat just above them instead.
  probe:
    top: [0, 0.15, 1.10]
    length: 0.08
    radius: 0.01
    share: 0.3
