# The benchmark scene set for the figures: 20 synthetic ScanNet-format scenes (3-8 m rooms of the four
# kinds, furnished with library objects, scanned like an RGB-D camera at ScanNet's density), read at
# 1 cm. About a minute: `scripts/run.sh configs/scenes-benchmark.yaml`.
version: 1
run:
  output: out/scenes-benchmark
  seed: 2026
  threads: 0
stages:
  - tag: objects
    type: assets.objects
  - tag: scenes
    type: synthesize.scenes
    inputs: [objects]
    options:
      count: 20
      room_size: [3.0, 8.0]
      room_kinds: [kitchen, office, living_room, bedroom, garage]   # garages: the sport bike (Ride)
  - tag: read
    type: readers.scannet
    options:
      voxel_size: 0.01
