# The serving (configs/serving.yaml: every value is explained there) tossed: jerked 4 cm forward with the far side raised and back, once a second.
# Until t = 1 s it is the serving itself, bit for bit, so the clips of configs/sets/default.yaml
# start from one state. pan.motion is documented in docs/scene.md.
scene:
  name: toss
  seed: 450
  duration_s: 4.0
  fps: 28.0
pan:
  radius_m: 0.1625
  wall_height_m: 0.064
  floor:
    restitution: 0.0
    friction: 0.5
  wall:
    restitution: 0.0
    friction: 0.3
  motion:                # from t = 1 s, when the poured portion has settled
    - kind: keyframes
      interpolation: smooth
      keys:                # [t_s, x_m, y_m, tilt_x_deg, tilt_y_deg]
        - [1.00, 0, 0.00, 0, 0]
        - [1.15, 0, 0.04, 8, 0]
        - [1.40, 0, 0.00, 0, 0]
        - [2.00, 0, 0.00, 0, 0]
        - [2.15, 0, 0.04, 8, 0]
        - [2.40, 0, 0.00, 0, 0]
        - [3.00, 0, 0.00, 0, 0]
        - [3.15, 0, 0.04, 8, 0]
        - [3.40, 0, 0.00, 0, 0]
noodles:
  count: 450
  masses_per_noodle: 25
  length_m: 0.25
  diameter_m: 0.002
  mass_kg: 0.00089
  stretch_stiffness: 1.0
  bend_stiffness: 0.05
  damping: 0.05
  placement:
    drop_height_m: 0.01
    layer_spacing_m: 0.003
    radius_fraction: 1.0
    curl: 1.0
contact:
  model: impulse
  broadphase: grid
  restitution: 0.0
  friction: 0.4
tools:
  - kind: chopstick
    radius_m: 0.004
    height_m: 0.08
    path:
      kind: figure8
      center_m: [0.0, -0.03]
      radius_m: 0.085
      period_s: 4.0
  - kind: chopstick
    radius_m: 0.004
    height_m: 0.08
    path:
      kind: random_walk
      center_m: [0.0, 0.075]
      bound_m: 0.045
      speed_m_s: 0.12
      turn_rate: 4.0
solver:
  integrator: xpbd
  dt_s: 0.004464285714285714
  substeps: 4
  iterations: 2
render:
  frame_size_px: 256
  supersample: 2
output:
  checkpoint_every_s: 1.0
