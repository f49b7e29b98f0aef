# The evaluation of the paper's section IV on the 20-scene benchmark set: all 85 pairs trained and
# agglomerated at 0.5, 0.75 and 1 cm, predictions with every score from 0.3 up written (for the ROC) with each
# agglomerated descriptor (normalised by the kept keypoints, by every trained keypoint as the paper's
# N^k, and with the printed Eq. 3 kernel) and with the single-pair baseline on the same test points, then the
# evaluation (oracle verdicts, ground-truth surfaces, Table I against the baseline, ROC).
#   scripts/run.sh configs/evaluate.yaml
# Long on a 2-core machine (the single baseline is the slow part); a quicker look:
#   scripts/run.sh configs/evaluate.yaml --set stages.scenes.options.count=3
version: 1
run:
  output: out/evaluate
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
