# The physical-fidelity check in ten minutes: all 85 pairs trained and agglomerated at 1 cm, the
# first 4 rooms of the benchmark set (a kitchen with the sink, two garages with the sport bike, a
# living room with the clothes rack),
# predictions with the agglomerated descriptor and with the single-pair baseline on the same test
# points (every score from 0.3 up written, for the ROC), and the evaluation (oracle, Table I).
#   scripts/run.sh configs/fidelity.yaml
# The paper's training and agglomeration, to compare (README, "Fill and Hang"):
#   scripts/run.sh configs/fidelity.yaml --set run.output=out/fidelity-paper \
#     --set stages.train.options.focus=false --set stages.agglomerate.options.key=affordance
version: 1
run:
  output: out/fidelity
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects
  - tag: pairs
    type: assets.pairs
  - tag: train
    type: train.interaction
    inputs: [objects, pairs]
  - tag: agglomerate
    type: agglomerate.descriptors
    inputs: [train]
    options:
      cell_sizes: [0.01]
  - tag: scenes
    type: synthesize.scenes
    inputs: [objects]
    options:
      count: 4
      room_size: [3.0, 8.0]
      room_kinds: [kitchen, office, living_room, bedroom, garage]
  - tag: read
    type: readers.scannet
    options:
      voxel_size: 0.01
  - tag: predict_1
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.01, write_scores_from: 0.3}
  - tag: single
    type: predict.affordances
    inputs: [read, train, objects]
    options: {mode: single, write_scores_from: 0.3}
  - tag: evaluate
    type: evaluate.affordances
    inputs: [read, predict_1, single, objects, pairs]
  - tag: audit
    type: render.audit
    inputs: [evaluate, read, predict_1, objects]
    options: {per_group: 4, width: 480, height: 360}
