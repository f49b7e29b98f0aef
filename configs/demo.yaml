# The demo: the object library, the training poses and Interaction Tensors of one pair per category,
# two small synthetic ScanNet-format scenes read back like real ScanNet folders and stored as
# OpenVDB points grids, the agglomerated descriptor, predictions on both scenes (agglomerated, with
# either normaliser, and the one-pair-at-a-time baseline), their evaluation (geometric oracle,
# ground truth, Table I), the assignment of what can happen at once, renders of the scenes and the
# pairs, and the report (out/demo/report/report.html): a small version of configs/paper.yaml.
# About a minute and a half on 2 cores once built: `scripts/run.sh configs/demo.yaml`.
version: 1
run:
  output: out/demo
  seed: 7
  threads: 0
stages:
  - tag: objects
    type: assets.objects          # every object of configs/objects, meshed in the object frame
  - tag: pairs
    type: assets.pairs            # pose each query object against its scene object, check contact
    options:
      pairs: [Place-mug, Fill-glass, Hang-coat-hanger, Sit-human-sitting, Ride-human-riding]
  - tag: train
    type: train.interaction       # the Interaction Tensor of each posed pair
    inputs: [objects, pairs]
  - tag: scenes
    type: synthesize.scenes       # furnished rooms with library objects, scanned like an RGB-D camera
    inputs: [objects]
    options:
      count: 2
      room_size: [3.0, 5.0]
      resolution: 0.05
  - tag: read
    type: readers.scannet
    options:
      voxel_size: 0.02
  - tag: agglomerate
    type: agglomerate.descriptors # paper Algorithm 1 over the five descriptors
    inputs: [train]
    options:
      cell_sizes: [0.01]
  # Threshold 0.5 (the authors' code's; the paper's is 0.7): the demo's five pairs are few and its
  # scenes small, and at 0.7 the single baseline matches nothing here, leaving nothing to compare.
  # Named once (the YAML anchor &threshold; *threshold repeats it); the evaluation, the assignment
  # and the report take it from what the prediction stages recorded.
  # No refinement of near misses (refine: []): it is made for 0.7, and from 0.3 (0.2 under 0.5) up
  # it takes the Fill pairs' noise on bare floors for near misses and finds floor spots at 0.53.
  - tag: predict
    type: predict.affordances     # every pair and orientation at 1 % of each scene's points
    inputs: [read, agglomerate, objects]   # objects: the query meshes of the collision test
    options: {threshold: &threshold 0.5, write_scores_from: 0.3, refine: []}   # &threshold: named once
  - tag: predict_trained
    type: predict.affordances     # the same, normalised by every trained keypoint (the paper's N^k)
    inputs: [read, agglomerate, objects]
    options: {threshold: *threshold, normaliser: trained, write_scores_from: 0.3, refine: []}
  - tag: predict_single
    type: predict.affordances     # the baseline on the same test points: one pair after another
    inputs: [read, train, objects]
    options: {mode: single, threshold: *threshold, refine: []}
  # Fig. 8: the agglomerated descriptor of 1 and 3 of the pairs, timed on the same test points.
  - tag: agglomerate_1
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.01], pairs: [Sit-human-sitting]}
  - tag: agglomerate_3
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.01], pairs: [Sit-human-sitting, Place-mug, Fill-glass]}
  - tag: predict_1_pair
    type: predict.affordances
    inputs: [read, agglomerate_1, objects]
    options: {threshold: *threshold, refine: []}
  - tag: predict_3_pairs
    type: predict.affordances
    inputs: [read, agglomerate_3, objects]
    options: {threshold: *threshold, refine: []}
  - tag: evaluate
    type: evaluate.affordances    # oracle verdicts, ground-truth surfaces, agglomerated against the baseline
    inputs: [read, predict, predict_trained, predict_single, objects, pairs]   # judged at their threshold
  - tag: assign
    type: scene.assign            # the predictions that can all happen at once, objects placed
    inputs: [read, predict, objects]
  - tag: render
    type: render.scenes           # offline renders of the assigned scenes (Embree, OpenImageIO)
    inputs: [read, assign, objects]
    options: {width: 640, height: 480}
  - tag: render_pairs
    type: render.pairs            # each pair's Interaction Tensor (paper Figs. 2-3) and a montage
    inputs: [pairs, train]
    options: {width: 640, height: 480}
  - tag: audit
    type: render.audit            # a sample of the oracle's verdicts per category and verdict, for a person to check
    inputs: [evaluate, read, predict, objects]
    options: {per_group: 2, width: 480, height: 360}
  - tag: report
    type: report.figures          # Figs. 7-10, Table I and report.html (matplotlib), from the recorded outputs
    inputs: [agglomerate, predict, predict_trained, predict_single, predict_1_pair, predict_3_pairs, evaluate, render,
             render_pairs, audit]
