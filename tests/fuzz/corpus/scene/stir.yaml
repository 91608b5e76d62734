# stir.yaml — one chopstick stirring 60 noodles round in a circle: a tidy, periodic motion
# (compare paper.yaml's untidy random walk). Every key is documented in docs/scene.md; keys left
# out take their defaults. SI units; z is up, the pan floor is z = 0, the pan axis is x = y = 0.

scene:
  name: stir             # label stored in the clip
  seed: 7                # RNG seed (integer >= 0): initial placement
  duration_s: 8.0        # simulated length, s (4 turns of the chopstick)
  fps: 28.0              # recorded frames per second

pan:
  radius_m: 0.1625       # floor radius, m
  wall_height_m: 0.064   # side wall height, m

noodles:
  count: 60              # number of noodles
  masses_per_noodle: 8   # point masses per noodle (7 segments), >= 2
  length_m: 0.14         # rest length of one noodle, m
  diameter_m: 0.002      # thickness, m (below the 0.02 m segment length)
  mass_kg: 0.00045       # mass of one noodle, kg
  bend_stiffness: 0.05   # xpbd bending fraction in [0, 1]
  placement:
    radius_fraction: 0.6 # start within 60 % of the pan radius, (0, 1]

contact:
  model: impulse         # impulse | thesis
  friction: 0.3          # noodle-noodle Coulomb friction, >= 0

tools:
  - kind: chopstick
    radius_m: 0.004      # chopstick radius, m
    height_m: 0.08       # vertical extent from the floor, m
    path:
      kind: circle       # axis moves on a circle at constant speed
      center_m: [0.0, 0.0] # circle centre, m (x, y)
      radius_m: 0.07     # circle radius, m (|center| + radius + tool radius <= pan radius)
      period_s: 2.0      # seconds per turn

solver:
  integrator: xpbd       # explicit_euler | symplectic_euler | xpbd
  dt_s: 0.004464285714285714  # step, s (1/28/8)
  substeps: 4            # substeps per step

output:
  checkpoint_every_s: 1.0  # simulated seconds between checkpoints (for --resume)
