name: sweep
clips:
  - {name: rest, scene: a.yaml, motion: {kind: rest}}
sweep:
  scene: a.yaml
  name: s
  render: {first_frame: 1, frame_count: 4}
  motion: {kind: swing, axis: x, frequency_hz: 1.5, amplitude_m: 0.03}
  cases:
    - {noodles.damping: 0.1, "tools[0].path.period_s": 2.0}
  grid:
    scene.seed: [1..3, 7]
    noodles.bend_stiffness: [0.02, -1e-3]
