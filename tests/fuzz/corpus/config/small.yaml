version: 1
run: {output: out/x, seed: 3, threads: 2}
stages:
  - tag: scenes
    type: synthesize.scenes
    options: {count: 2, room_size: [3, 3.5]}
  - {tag: read, type: readers.scannet, inputs: [scenes], options: {voxel_size: 0.05}}
