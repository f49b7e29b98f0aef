# The demo: two small synthetic ScanNet-format scenes, read back like real ScanNet folders and stored
# as OpenVDB points grids. Runs in seconds; `scripts/run.sh configs/demo.yaml`.
version: 1
run:
  output: out/demo
  seed: 7
  threads: 0
stages:
  - tag: scenes
    type: synthesize.scenes
    options:
      count: 2
      room_size: [3.0, 5.0]
      resolution: 0.05
  - tag: read
    type: readers.scannet
    options:
      voxel_size: 0.02
