# paper-thesis.yaml — paper.yaml with the thesis's own numerics: explicit Euler ([3.1]-[3.3]),
# the whole-velocity contact exchange ([3.7]/[3.8]) and the all-pairs search. It reproduces the
# method, not the speed: explicit Euler needs a tiny step (here 1e-5 s, 3,571 steps per frame),
# so this bake is slow by design. With a force integrator, stiffness is in N/m.
# Every key is documented in docs/scene.md.

scene:
  name: paper-thesis     # label stored in the clip
  seed: 2013             # RNG seed
  duration_s: 10.0       # simulated length, s
  fps: 28.0              # frames per second

pan:
  radius_m: 0.1625       # floor radius, m (32.5 cm diameter)
  wall_height_m: 0.064   # side wall height, m (6.4 cm)

noodles:
  count: 50              # noodles
  masses_per_noodle: 6   # masses per noodle (5 segments)
  length_m: 0.12         # rest length of one noodle, m
  diameter_m: 0.002      # thickness, m
  mass_kg: 0.0004        # mass of one noodle, kg
  stretch_stiffness: 20.0  # F_S spring constant, N/m
  bend_stiffness: 0.2      # F_R spring constant, N/m
  damping: 0.5             # F_D: fraction of critical damping of each spring, >= 0

contact:
  model: thesis          # [3.7]/[3.8] averaged-segment exchange
  broadphase: brute      # every segment pair, as the thesis
  restitution: 0.2       # e

tools:
  - kind: chopstick
    radius_m: 0.004      # m
    height_m: 0.08       # m
    path:
      kind: random_walk  # untidy motion
      bound_m: 0.10      # m
      speed_m_s: 0.15    # m/s

solver:
  integrator: explicit_euler  # the thesis's [3.1]-[3.3]
  dt_s: 0.00001               # step, s
  substeps: 1                 # substeps per step

output:
  checkpoint_every_s: 0.25  # checkpoint often: this bake is long
