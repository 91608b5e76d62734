# paper.yaml — the thesis's scene (Virtual Cooking Class, ch. 3-4): 50 spaghetti noodles of
# 6 point masses (5 segments) each, dropped into a frying pan 32.5 cm across with a 6.4 cm side
# wall, stirred "untidily" by two chopsticks on seeded random walks; 10 s recorded at 28 fps.
# Every key is documented in docs/scene.md (unit, default, range). SI units throughout;
# z is up, the pan floor is z = 0 and the pan's axis is x = y = 0.
#
# The thesis integrated with explicit Euler ([3.1]-[3.3]) and whole-velocity contact exchange
# ([3.7]/[3.8]); this file uses the stable defaults (xpbd, impulse contact) so it bakes in well
# under a second. configs/paper-thesis.yaml keeps the thesis's own integrator and contact model.

scene:
  name: paper            # label stored in the clip and shown by `bake info`
  seed: 2013             # RNG seed (integer >= 0): placement and random-walk chopsticks
  duration_s: 10.0       # simulated length, s (thesis: about 10 s)
  fps: 28.0              # recorded frames per second (thesis: 28)

pan:
  radius_m: 0.1625       # floor radius, m (thesis: 32.5 cm diameter)
  wall_height_m: 0.064   # side wall height, m (thesis: 6.4 cm)
  floor:
    restitution: 0.1     # bounce off the floor, 0 (none) .. 1 (elastic)
    friction: 0.4        # Coulomb friction coefficient against the floor, >= 0
  wall:
    restitution: 0.1     # bounce off the side wall, 0 .. 1
    friction: 0.2        # Coulomb friction coefficient against the wall, >= 0

noodles:
  count: 50              # number of noodles (thesis: 50)
  masses_per_noodle: 6   # point masses per noodle, >= 2; segments = masses - 1 (thesis: 6)
  length_m: 0.12         # rest length of one whole noodle, m
  diameter_m: 0.002      # noodle thickness, m; must be below the segment length (0.024 m here)
  mass_kg: 0.0004        # mass of one whole noodle, kg (cooked spaghetti, about 0.4 g for 12 cm)
  stretch_stiffness: 1.0 # xpbd: fraction in (0, 1], 1 = inextensible; force integrators: N/m
  bend_stiffness: 0.05   # xpbd: fraction in [0, 1]; force integrators: N/m (soft: cooked pasta)
  damping: 0.02          # damping ratio of the springs (xpbd: decay rate), >= 0
  placement:
    drop_height_m: 0.03    # height of the lowest noodle above the floor at t = 0, m
    layer_spacing_m: 0.004 # vertical gap between successive noodles as they are stacked, m
    radius_fraction: 0.7   # noodles start within this fraction of the pan radius, (0, 1]
    curl: 0.3              # random waviness of the initial shapes, 0 (straight) .. 1

contact:
  model: impulse         # noodle-noodle response: impulse (default) | thesis ([3.7]/[3.8])
  broadphase: grid       # candidate pair search: grid (default) | brute (all pairs, the thesis)
  restitution: 0.2       # e in [3.7]/[3.8], 0 .. 1
  friction: 0.3          # Coulomb friction between noodles (impulse model), >= 0
  distance_m: 0.0        # contact distance D of [3.5], m; 0 = the noodle diameter

tools:                   # chopsticks: vertical segments moving in the xy plane (SPEC A5)
  - kind: chopstick
    radius_m: 0.004      # chopstick radius, m
    height_m: 0.08       # length of the vertical segment from the floor up, m
    path:
      kind: random_walk  # untidy motion: a seeded random walk (thesis: "雑然とした")
      center_m: [0.0, 0.0] # centre of the region it wanders in, m (x, y)
      bound_m: 0.10      # it stays within this distance of center_m, m
      speed_m_s: 0.15    # mean speed, m/s
      turn_rate: 4.0     # how fast its heading wanders, rad/sqrt(s)
  - kind: chopstick
    radius_m: 0.004
    height_m: 0.08
    path:
      kind: random_walk
      center_m: [0.02, -0.01]
      bound_m: 0.09
      speed_m_s: 0.12
      turn_rate: 5.0

solver:
  integrator: xpbd       # explicit_euler (the thesis, [3.1]-[3.3]) | symplectic_euler | xpbd (default)
  dt_s: 0.004464285714285714  # step size, s (1/28/8: 8 steps per frame); must be <= 1/fps
  substeps: 4            # substeps per step
  iterations: 1          # constraint iterations per substep (xpbd)
  gravity_m_s2: 9.81     # |g| along -z, m/s^2

render:                  # how `bake render` draws frames (docs/scene.md, "render")
  frame_size_px: 256     # side of one square frame, px (even); it spans the pan's diameter, more if the pile strays
  supersample: 2         # n x n samples per pixel, 1 .. 4

output:
  checkpoint_every_s: 1.0  # simulated seconds between checkpoints in the clip (for --resume)
