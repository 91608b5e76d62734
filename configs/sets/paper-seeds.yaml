# A seed sweep (docs/set-format.md, "Sweeps"): the scene of configs/paper.yaml baked 16 times,
# scene.seed 1 to 16, one clip each (seed-1 ... seed-16): 16 untidy stirs of one portion. Each
# clip's scene text is paper.yaml with its seed set, written to OUTDIR/<clip>/scene.yaml. The
# atlases are small (128 px, one supersample, 28 frames from t = 1 s) to keep the bake quick:
# 16 clips in 12 s on one thread. Another seed drops the noodles elsewhere, so no two clips come
# within max_cost of each other (set.json lists no cross-clip transitions); the set shows a
# sweep, not a set for the kiosk.
#   bake set configs/sets/paper-seeds.yaml -o data/paper-seeds
name: paper-seeds
sweep:
  scene: ../paper.yaml
  render: {first_frame: 28, frame_count: 28, frame_size_px: 128, supersample: 1}
  motion: {kind: rest}
  grid:
    scene.seed: [1..16]
transitions: {max_cost: 2.0}
