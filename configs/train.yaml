# Training of every affordance-object pair at the authors' densities (100k query and 300k scene
# samples, 512 keypoints, 8 orientations): the object library, all 85 training poses and all 85
# Interaction Tensors, then their agglomeration at the paper's three cell sizes (Fig. 7).
# `scripts/run.sh configs/train.yaml`; train/timings.json has seconds per pair.
version: 1
run:
  output: out/train
  seed: 1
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
    options:
      cell_sizes: [0.005, 0.0075, 0.01]
