# Affordances in your own ScanNet v2 scans. Give the folder that holds the scene folders
# (scene0000_00/ with scene0000_00_vh_clean_2.ply and scene0000_00.txt, as ScanNet's download
# script lays them out):
#   scripts/run.sh configs/scannet.yaml --set stages.read.options.root=/data/scannet/scans
# and, to take a few scenes first:
#   ... --set 'stages.read.options.scenes=[scene0000_00, scene0001_*]'
# All 85 pairs trained and agglomerated at 1 cm (about 5 minutes once, on 2 cores, then reused),
# every scene read (axisAlignment applied) and stored at 1 cm, predictions at 1 % of its points
# (agglomerated, and the single-pair baseline on the same test points), the oracle's verdicts and
# the comparison with the baseline (no ground truth is needed: a folder with a
# <scene>_groundtruth.json also gets recall of its afforded places), what can happen at once, renders,
# the audit and the report: out/scannet/report/report.html. The paper does not publish its scene
# list, so every scene under the root is read unless `scenes` says otherwise. Several machines:
#   scripts/slurm/submit.sh configs/scannet.yaml 20 -- --set stages.read.options.root=/data/scannet/scans
version: 1
run:
  output: out/scannet
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects          # the 68 query objects and the training scene objects
  - tag: pairs
    type: assets.pairs            # the training pose of every pair of configs/affordances
    inputs: [objects]
  - tag: train
    type: train.interaction       # their Interaction Tensors
    inputs: [objects, pairs]
  - tag: agglomerate
    type: agglomerate.descriptors # paper Algorithm 1
    inputs: [train]
    options: {cell_sizes: [0.01]}
  - tag: read
    type: readers.scannet         # your scans: give the root with --set stages.read.options.root=...
    inputs: []
    options: {root: "", scenes: [], voxel_size: 0.01}
  - tag: predict
    type: predict.affordances     # every pair and orientation at once, threshold 0.7
    inputs: [read, agglomerate, objects]
  - tag: single
    type: predict.affordances     # the baseline: one pair after another, on the same test points
    inputs: [read, train, objects]
    options: {mode: single}
  - tag: evaluate
    type: evaluate.affordances    # the oracle's verdicts and the comparison with the baseline
    inputs: [read, predict, single, objects, pairs]
  - tag: assign
    type: scene.assign            # the predictions that can all happen at once, posed
    inputs: [read, predict, objects]
  - tag: render
    type: render.scenes           # an overview, a top view and a close-up per category of each scene
    inputs: [read, assign, objects]
  - tag: audit
    type: render.audit            # a sample of the oracle's verdicts, for a person to check
    inputs: [evaluate, read, predict, objects]
  - tag: report
    type: report.figures          # report.html: the figures, the evaluation, the renders
    inputs: [agglomerate, predict, single, evaluate, render, audit]
