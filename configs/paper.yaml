# Every figure and table of the paper from one command, on the 20-scene benchmark set: all 85 pairs
# trained and agglomerated at 0.5, 0.75 and 1 cm, predictions with each descriptor and the single
# baseline (configs/evaluate.yaml's stages, the same tags and options), the evaluation (Table I,
# Fig. 9, the oracle's ROC), Fig. 8's sweep over the number of pairs, the assignment of what can
# happen at once in each scene, renders of the scenes and of every trained pair, and report.html.
#   scripts/run.sh configs/paper.yaml                    # out/paper/report/report.html
# Long on a 2-core machine (hours: the single baseline over 20 scenes is the slow part); the same
# on 3 scenes:
#   scripts/run.sh configs/paper.yaml --set stages.scenes.options.count=3
# A run folder of configs/evaluate.yaml can be reused (--set run.output=out/evaluate): its stages
# are unchanged here and are skipped.
version: 1
run:
  output: out/paper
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
      cell_sizes: [0.005, 0.0075, 0.01]
  - tag: scenes
    type: synthesize.scenes          # the benchmark set of configs/scenes-benchmark.yaml
    inputs: [objects]
    options:
      count: 20
      room_size: [3.0, 8.0]
      room_kinds: [kitchen, office, living_room, bedroom, garage]   # garages: the sport bike (Ride)
  - tag: read
    type: readers.scannet
    options:
      voxel_size: 0.01
  - tag: predict_05
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.005, write_scores_from: 0.3}
  - tag: predict_075
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.0075, write_scores_from: 0.3}
  - tag: predict_1
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.01, write_scores_from: 0.3}
  - tag: predict_05_trained
    type: predict.affordances        # normalised by every trained keypoint (the paper's N^k), to compare
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.005, normaliser: trained, write_scores_from: 0.3}
  - tag: predict_075_trained
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.0075, normaliser: trained, write_scores_from: 0.3}
  - tag: predict_1_trained
    type: predict.affordances
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.01, normaliser: trained, write_scores_from: 0.3}
  - tag: predict_1_paper
    type: predict.affordances        # the printed Eq. 3 instead of the authors' kernel, to compare
    inputs: [read, agglomerate, objects]
    options: {cell_size: 0.01, kernel: paper, write_scores_from: 0.3}
  - tag: single
    type: predict.affordances
    inputs: [read, train, objects]
    options: {mode: single, write_scores_from: 0.3}
  - tag: evaluate
    type: evaluate.affordances
    inputs: [read, predict_05, predict_075, predict_1, predict_05_trained, predict_075_trained, predict_1_trained,
             predict_1_paper, single, objects, pairs]
  # Fig. 8: the agglomerated descriptor (0.5 cm) of 1, 2, 10 and 18 pairs, as the paper adds pairs
  # to it starting from Sitting-human, predicted on two scenes (the 85-pair point is predict_05); the
  # one-by-one curve comes from the single baseline's time per pair.
  - tag: agglomerate_1
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.005], pairs: [Sit-human-sitting]}
  - tag: agglomerate_2
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.005], pairs: [Sit-*, Ride-*]}
  - tag: agglomerate_10
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.005], pairs: [Sit-*, Ride-*, Fill-*]}
  - tag: agglomerate_18
    type: agglomerate.descriptors
    inputs: [train]
    options: {cell_sizes: [0.005], pairs: [Sit-*, Ride-*, Fill-*, Hang-*]}
  - tag: sweep_1
    type: predict.affordances        # the sweep times the paper's scoring: no refinement of near misses
    inputs: [read, agglomerate_1, objects]
    options: {cell_size: 0.005, refine: [], scenes: [scene9000_00, scene9001_00]}
  - tag: sweep_2
    type: predict.affordances
    inputs: [read, agglomerate_2, objects]
    options: {cell_size: 0.005, refine: [], scenes: [scene9000_00, scene9001_00]}
  - tag: sweep_10
    type: predict.affordances
    inputs: [read, agglomerate_10, objects]
    options: {cell_size: 0.005, refine: [], scenes: [scene9000_00, scene9001_00]}
  - tag: sweep_18
    type: predict.affordances
    inputs: [read, agglomerate_18, objects]
    options: {cell_size: 0.005, refine: [], scenes: [scene9000_00, scene9001_00]}
  - tag: assign
    type: scene.assign               # what can happen at once in each scene (the paper's Fig. 6)
    inputs: [read, predict_05, objects]
  - tag: render
    type: render.scenes
    inputs: [read, assign, objects]
  - tag: render_pairs
    type: render.pairs               # every pair's Interaction Tensor (Figs. 2-3) and a montage
    inputs: [pairs, train]
  - tag: report
    type: report.figures
    inputs: [agglomerate, predict_05, predict_075, predict_1, predict_05_trained, predict_075_trained,
             predict_1_trained, predict_1_paper, single, sweep_1, sweep_2, sweep_10, sweep_18, evaluate, render,
             render_pairs]
