# serving.yaml — a real serving (issue 16): one cook's portion of spaghetti in the thesis's pan,
# about 0.4 kg of cooked noodles (450 strands, 2 mm x 25 cm, 0.89 g each), poured in and stirred
# by two chopsticks; 8 s at 28 fps (224 frames: one 16 x 14 atlas page at 256 px).
# Every key is documented in docs/scene.md (its section "A real serving" sums this file up).
# SI units; z is up, the pan floor is z = 0 and the pan's axis is x = y = 0.
#
# How the values were chosen (bakes of 8 s on this 2-core machine, shared with other builds;
# figures at the last frame, by h5py from /frames/positions; "ratio" = end-to-end distance /
# length of a strand, 1.0 for a stick; configs/paper.yaml's clip: ratio 0.981, 9.3 deg per
# joint of 2.4 cm):
#   (the next three with solver.iterations 1 and the random walk reaching 1 cm from the wall)
#   bend_stiffness 0.01 / 0.05 / 0.2 -> ratio 0.67 / 0.69 / 0.70, turning 29 / 23 / 19 deg per
#     1 cm joint; 0.01 leaves crumpled, angular strands, 0.2 fights the stretch links (max
#     strain 8 %) and let a pair interpenetrate at the landing; 0.05 drapes in smooth
#     curves (kept);
#   damping 0.05 / 0.2 -> the same curvature and settling (the stirring keeps the motion);
#   masses_per_noodle 25 / 31 -> ratio 0.69 / 0.68, 1.4x the CPU time for 31 (25 kept);
#   solver.iterations 1 / 2 -> max strain 5 % / 2.6 % for 10 % more CPU time (2 kept);
#   placement: long noodles pack only about 2 to a layer, so the serving starts as a column
#     that is poured into the pan: 0.6 m tall with radius_fraction 1.0, 1.0 m with 0.8. It
#     lands within 0.43 s (frame 12) and is a settled, stirred pile from then on; for an
#     atlas without the pour, `bake render clip.h5 -o atlas --first-frame 12`.
# Result (this file): ratio 0.69 (median 0.76, none above 0.94), 21 deg per joint (31 deg
# between segments 2.1 cm apart), 15 deg per joint seen from above; it stays curved (ratio
# 0.75 at 0.5 s, 0.69 at 4 s and at 8 s); pile 6 mm deep on average, 23 mm at most; 0
# interpenetrating pairs at every frame end. Other seeds with these settings: 451 had one pair
# at one frame, 452 none. `bake simulate`: 36 s wall (67 s CPU) on 2 nearly idle cores, up to
# 104 s when they were shared with other builds; `bake render` of the 224 frames: 17 s.

scene:
  name: serving          # label stored in the clip
  seed: 450              # RNG seed (integer >= 0): placement and the random-walk chopstick
  duration_s: 8.0        # simulated length, s: 0.4 s of pouring, then 7.6 s of stirring (2 figure-eights)
  fps: 28.0              # recorded frames per second (as the other scenes)

pan:
  radius_m: 0.1625       # floor radius, m (the thesis's 32.5 cm pan, as every scene)
  wall_height_m: 0.064   # side wall height, m (6.4 cm)
  floor:
    restitution: 0.0     # bounce off the floor, 0 .. 1: wet cooked pasta does not bounce
    friction: 0.5        # Coulomb friction against the floor, >= 0: starchy pasta on steel (not varied)
  wall:
    restitution: 0.0     # bounce off the side wall, 0 .. 1
    friction: 0.3        # Coulomb friction against the wall, >= 0

noodles:
  count: 450             # number of strands (a portion: 400-500)
  masses_per_noodle: 25  # point masses per strand (24 segments of 1.04 cm): enough joints to curve
  length_m: 0.25         # rest length of one strand, m (spaghetti: 25 cm)
  diameter_m: 0.002      # thickness, m (cooked spaghetti: 2 mm; the contact distance too)
  mass_kg: 0.00089       # mass of one strand, kg: 0.4 kg / 450 = 0.89 g (a 2 mm x 25 cm cylinder
                         # of cooked pasta, 1050 kg/m^3, is 0.82 g); 450 x 0.89 g = 0.40 kg
  stretch_stiffness: 1.0 # xpbd fraction in (0, 1]: 1 = inextensible (pasta barely stretches)
  bend_stiffness: 0.05   # xpbd fraction in [0, 1]: soft, cooked (0.01 crumples, 0.2 stiffens; see above)
  damping: 0.05          # xpbd decay rate of the links' relative velocity, >= 0 (0.2 measured the same)
  placement:
    drop_height_m: 0.01    # height of the lowest strand above the floor at t = 0, m
    layer_spacing_m: 0.003 # vertical gap between stacked layers, m (the least allowed: 1.5 x 2 mm)
    radius_fraction: 1.0   # strands start within the whole pan: the lowest column (0.6 m; 1.0 m at 0.8)
    curl: 1.0              # waviness of the initial shapes, 0 .. 1: the most, cooked strands are not straight

contact:
  model: impulse         # noodle-noodle response: impulse | thesis
  broadphase: grid       # candidate pair search: grid | brute (all pairs: far too slow here)
  restitution: 0.0       # e, 0 .. 1: strands do not bounce off each other
  friction: 0.4          # Coulomb friction between strands, >= 0: starchy, a little sticky (not varied)

tools:                   # two chopsticks, each in its own half of the pan (closest in this clip: 3.0 cm
                         # between their surfaces), so neither pinches strands against the other
  - kind: chopstick
    radius_m: 0.004      # chopstick radius, m
    height_m: 0.08       # vertical extent from the floor, m (above the 2.3 cm pile)
    path:
      kind: figure8      # a figure-eight through center_m: x = r sin(w t), y = r/2 sin(2 w t)
      center_m: [0.0, -0.03] # figure-eight centre, m (x, y): the lower half of the pan
      radius_m: 0.085    # half-width, m: it reaches 0.10 m from the axis, 5.8 cm short of the wall
      period_s: 4.0      # seconds per loop: 2 loops in the clip, at most 0.19 m/s
  - kind: chopstick
    radius_m: 0.004      # chopstick radius, m
    height_m: 0.08       # vertical extent from the floor, m
    path:
      kind: random_walk  # untidy motion, seeded by scene.seed
      center_m: [0.0, 0.075] # centre of its region, m (x, y): the upper half of the pan
      bound_m: 0.045     # stays within 4.5 cm of center_m, m: at least 3.8 cm from the wall (a walk
                         # let within 1 cm of the wall crushed a pair against it)
      speed_m_s: 0.12    # mean speed, m/s
      turn_rate: 4.0     # how fast its heading wanders, rad/sqrt(s)

solver:
  integrator: xpbd       # explicit_euler | symplectic_euler | xpbd (stable; the others need tiny steps)
  dt_s: 0.004464285714285714  # step, s (1/28/8: 8 steps per frame)
  substeps: 4            # substeps per step (6 cost 1.4x and did not remove the rare pair)
  iterations: 2          # constraint iterations per substep: max strain 2.6 % instead of 5 %

render:                  # how `bake render` draws frames
  frame_size_px: 256     # side of one square frame, px: 224 frames on one 4096 x 3584 page
  supersample: 2         # n x n samples per pixel, 1 .. 4

output:
  checkpoint_every_s: 1.0  # simulated seconds between checkpoints (for --resume)
