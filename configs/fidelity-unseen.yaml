# Fidelity on furniture no pair was trained on: all 85 pairs trained and agglomerated at 1 cm, the
# 20 rooms of the unseen-furniture benchmark (configs/benchmark-unseen.yaml: 4 of each kind, every
# seat, bed, sofa, rack, sink, table, desk, counter, shelf and vehicle a catalogue model that no
# pair saw), predictions with the agglomerated descriptor and with the single-pair baseline on the
# same test points (scores from 0.3 up written, for the ROC), and the evaluation (oracle, Table I,
# afforded places per furniture model).
#   scripts/run.sh configs/fidelity-unseen.yaml
# At 2 mm of surface noise:
#   scripts/run.sh configs/fidelity-unseen.yaml --set run.output=out/fidelity-unseen-2mm \
#     --set stages.scenes.options.surface_noise=0.002
version: 1
run:
  output: out/fidelity-unseen
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects
  - tag: furniture
    type: assets.objects
    options:
      library: configs/furniture
  - tag: pairs
    type: assets.pairs
    inputs: [objects]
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
    inputs: [objects, furniture]
    options:
      count: 20
      room_size: [3.0, 8.0]
      room_kinds: [kitchen, office, living_room, bedroom, garage]
      kind_order: cycle
      furniture: unseen
  - tag: read
    type: readers.scannet
    inputs: [scenes]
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
  - tag: audit_single
    type: render.audit              # the baseline's verdicts, sampled the same way
    inputs: [evaluate, read, single, objects]
    options: {run: single, per_group: 4, width: 480, height: 360}
