# The default clip set (docs/set-format.md): the serving of configs/serving.yaml as a visitor
# works it, one clip per motion the player recognises (docs/player-model.md). Every clip starts
# from the same settled serving (its pan starts moving at t = 1 s, frame 28), so every atlas shows
# frames 28-47 (0.7 s: a swing's period), where the clips branch from one state and cross-clip
# transitions exist (starting 0.5 s later, at frame 42, the states had drifted too far apart for
# any). 192 px (256 like data/atlas takes 6.5 MB an atlas, 192 px 4 MB).
#   bake set configs/sets/default.yaml -o data/set
name: default
clips:
  - name: rest           # today's untidy stir, the pan held still
    scene: ../serving.yaml
    render: {first_frame: 28, frame_count: 20, frame_size_px: 192}
    motion: {kind: rest}
  - name: swing-x        # swung left-right (pan.motion of configs/motion/swing-x.yaml)
    scene: ../motion/swing-x.yaml
    render: {first_frame: 28, frame_count: 20, frame_size_px: 192}
    motion: {kind: swing, axis: x, frequency_hz: 1.5, amplitude_m: 0.025}
  - name: swing-y        # swung forward-back
    scene: ../motion/swing-y.yaml
    render: {first_frame: 28, frame_count: 20, frame_size_px: 192}
    motion: {kind: swing, axis: y, frequency_hz: 1.5, amplitude_m: 0.025}
  - name: circle         # moved round a circle, counter-clockwise
    scene: ../motion/circle.yaml
    render: {first_frame: 28, frame_count: 20, frame_size_px: 192}
    motion: {kind: circle, sense: ccw, frequency_hz: 1.0, amplitude_m: 0.02}
  - name: toss           # jerked forward and back, once a second
    scene: ../motion/toss.yaml
    render: {first_frame: 28, frame_count: 20, frame_size_px: 192}
    motion: {kind: jerk, axis: y, amplitude_m: 0.04}
transitions: {max_cost: 2.0}
