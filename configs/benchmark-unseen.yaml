# The unseen-furniture benchmark: 20 synthetic ScanNet-format rooms (4 of each kind, in turn:
# kitchen, office, living room, bedroom, garage) whose every seat, bed, sofa, rack, sink, table,
# desk, counter, shelf and vehicle is a real Sweet Home 3D model that no pair was trained on
# (configs/furniture/, 52 models, 3 to 5 of each kind), scanned like an RGB-D camera and read at
# 1 cm. The props on the tables and shelves are the object library's. The measure of
# generalisation; configs/scenes-benchmark.yaml is the benchmark of the training objects.
#   scripts/run.sh configs/benchmark-unseen.yaml
# Surface noise (docs/benchmarks: fidelity against it):
#   scripts/run.sh configs/benchmark-unseen.yaml --set stages.scenes.options.surface_noise=0.002
version: 1
run:
  output: out/benchmark-unseen
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects
  - tag: furniture
    type: assets.objects
    options:
      library: configs/furniture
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
    options:
      voxel_size: 0.01
