# Ride in the benchmark set's two garages (scene9001_00, scene9002_00: first_id 9001) with the five
# pairs that meet in a garage; 3.5 minutes here. `scripts/run.sh configs/garage.yaml`
version: 1
run:
  output: out/garage
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects
  - tag: pairs
    type: assets.pairs
    options:
      pairs: [Ride-human-riding, Sit-human-sitting, Place-mug, Hang-cap, Hang-coat-hanger]
  - tag: train
    type: train.interaction
    inputs: [objects, pairs]
  - tag: agglomerate
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.01]}
  - tag: scenes
    type: synthesize.scenes
    inputs: [objects]
    options:
      count: 2
      first_id: 9001
      room_size: [3.0, 8.0]
      room_kinds: [kitchen, office, living_room, bedroom, garage]
  - tag: read
    type: readers.scannet
    options: {voxel_size: 0.01}
  - tag: predict
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.01, write_scores_from: 0.3}
  - tag: single
    type: predict.affordances
    inputs: [read, train, objects]
    options: {mode: single, write_scores_from: 0.3}
  - tag: evaluate
    type: evaluate.affordances
    inputs: [read, predict, single, objects, pairs]
  - tag: assign
    type: scene.assign
    inputs: [read, predict, objects]
  - tag: render
    type: render.scenes
    inputs: [read, assign, objects]
    options: {width: 640, height: 480}
