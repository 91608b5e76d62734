# large.yaml — a big bake: 400 noodles of 24 masses (9,600 masses) stirred by a figure-eight
# chopstick and a random-walk one, 10 s at 28 fps. Meant to exercise the grid broad phase,
# threads (`--threads N`), progress output and checkpoints/resume on a long run.
# Every key is documented in docs/scene.md; keys left out take their defaults.

scene:
  name: large            # label stored in the clip
  seed: 400              # RNG seed (integer >= 0)
  duration_s: 10.0       # simulated length, s
  fps: 28.0              # recorded frames per second

pan:
  radius_m: 0.1625       # floor radius, m
  wall_height_m: 0.064   # side wall height, m

noodles:
  count: 400             # number of noodles
  masses_per_noodle: 24  # point masses per noodle (23 segments)
  length_m: 0.23         # rest length of one noodle, m (segments of 1 cm)
  diameter_m: 0.002      # thickness, m
  mass_kg: 0.0008        # mass of one noodle, kg
  bend_stiffness: 0.05   # xpbd bending fraction in [0, 1]
  placement:
    layer_spacing_m: 0.003 # vertical gap between stacked noodles, m (>= 1.5 x contact distance is enforced)
    radius_fraction: 0.85  # start within 85 % of the pan radius

contact:
  model: impulse         # impulse | thesis
  broadphase: grid       # grid | brute (brute is all pairs: very slow here)

tools:
  - kind: chopstick
    radius_m: 0.004
    height_m: 0.08
    path:
      kind: figure8      # a figure-eight around center_m
      center_m: [0.0, 0.0]
      radius_m: 0.09     # half-width of the figure-eight, m
      period_s: 3.0      # seconds per loop
  - kind: chopstick
    radius_m: 0.004
    height_m: 0.08
    path:
      kind: random_walk
      center_m: [0.0, 0.09]  # off the figure-eight's centre, where that one starts
      bound_m: 0.06      # stays within 6 cm of center_m (the two never close to under 1 cm)
      speed_m_s: 0.15    # mean speed, m/s

solver:
  integrator: xpbd
  dt_s: 0.004464285714285714  # step, s (1/28/8)
  substeps: 4

output:
  checkpoint_every_s: 0.5  # checkpoint twice per simulated second
