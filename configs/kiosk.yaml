# Player (kiosk) configuration. Strict: unknown keys are errors naming file:line:column.
# The app sections (atlas, display, input, kiosk, view) belong to player-app; the `model:`
# section below belongs to player-model (docs/player-model.md documents every key).

# --- app: the kiosk program (player-app; docs/player.md documents every key) ---
# What plays on the food: a clip set (a directory with set.json; the visitor's motion picks the
# clip) or a single atlas directory (a set of one). Relative to this file; `player --atlas DIR`
# overrides. Left out, the player plays the shipped set data/set when it exists, else data/atlas.
# atlas: ../data/set
display:
  fullscreen: true
  display: 0                        # monitor index
  width_px: 1280                    # window size when not fullscreen, and headless frame size (16..4096)
  height_px: 720
  vsync: true
  fps: 60                           # model step rate; --record writes dt_s = 1/fps
input:
  backends: wiimote, controller, keyboard   # in order of preference; the keyboard always works
  imu_timeout_s: 0.5                # a controller silent this long hands the pan to the keyboard
  wiimote:
    accel_counts_per_g: 100         # hid-wiimote accelerometer counts per g
    accel_zero_counts: [0, 0, 0]
    gyro_counts_per_deg_s: 20       # MotionPlus counts per deg/s
    gyro_sign: [1, 1, 1]
    mp_normalization: [0, 0, 0]     # xwii_iface_set_mp_normalization zero offsets (raw counts)
    mp_calibration_factor: 0        # 0: no runtime recalibration by the library
    rescan_s: 2.0                   # look for a remote this often while none is connected
  filter:                           # tilt fusion (complementary filter)
    accel_gain_per_s: 2.0
    accel_only_tau_s: 0.08
    gravity_band: 0.12
    rest_rate_rad_s: 0.06
    rest_time_s: 0.5
    bias_gain_per_s: 1.0
    yaw_return_per_s: 0.5
  keyboard:
    max_tilt_deg: 30
    tilt_rate_deg_s: 90
    shake_hz: 3
    shake_accel_m_s2: 12
kiosk:
  idle_s: 90                        # no input this long -> attract mode (0 = never)
  attract_trace: ../data/traces/stir.trace
  reset_key: r                      # keyboard reset
  reset_button: home                # Wii Remote reset
  health_interval_s: 60             # one health line on stderr this often, s (0 = never; SIGUSR1 always)
view:                               # display RGB in [0, 1]
  background: [0.09, 0.10, 0.13]
  food_base: [0.80, 0.62, 0.30]     # the food only when no atlas is loaded
  pan_floor: [0.20, 0.20, 0.21]
  pan_wall: [0.30, 0.30, 0.32]
  render_scale: 1.0                 # draw the scene at this fraction of the frame, then scale up (0.25..1; < 1 on software GL)

# --- model: the solid-group heightfield model (SPEC B) and noodle clock (SPEC C2-C4) ---
model:
  surface: half_elliptic_cylinder   # or half_ellipsoid (SPEC B3 / B4)
  seed: 1                           # particles and video-texture transitions
  reference_dt_s: 0.016666666666666666  # the per-frame constants below are per 1/60 s
  pan:
    radius_m: 0.1625                # thesis: 32.5 cm pan
    wall_height_m: 0.064            # thesis: 6.4 cm wall (spill boundary A/B)
    grid_points_across: 21          # 21 -> the thesis's 317 cells; at most 256
    wall_band_m: 0.017              # N_side [2.9]: cells this close to the wall
    container_stiffness_n_per_m: 0.0  # F_c: 0 for a flat floor
  food:
    mass_kg: 0.4
    volume_m3: 8.0e-4
    shape: mound                    # or flat
    mound_radius_m: 0.14
    gravity_m_s2: 9.81
  cylinder:                         # SPEC B3 [2.3]-[2.14]
    t1_m: 0.06                      # T_1
    t2_per_m2: 500.0                # T_2
    t2p_m_per_n: 0.004              # T'_2
    mu_n: 0.2                       # mu (static threshold, also for B4 and B7)
    mu_kinetic: 0.02                # mu'
    nu_m: 0.05                      # nu
  ellipsoid:                        # SPEC B4 [2.15]-[2.18]
    t1p: 1.5                        # T'_1
    t2p: 0.15                       # T'_2
    mu_kinetic_n: 0.1               # mu'
    upsilon_m: 0.05                 # upsilon'
  spill:                            # SPEC B6
    angle_of_repose_deg: 35.0       # theta
    particle_volume_m3: 2.0e-6
    max_free_particles: 1024
    free_particle_lifetime_s: 2.0
    spill_speed_m_s: 0.3
    existence_particles: 600
    existence_reference_height_m: 0.03
  collapse:                         # SPEC B7
    tolerance: 0.02
    sweeps_per_step: 2
    relaxation: 0.5
    max_steps: 600
    while_worked: true
  texture:                          # SPEC B8 [2.21]-[2.25]
    lambda: 0.8
    gain_per_m: 20.0
    max_offset_m: 0.08
  spatula:                          # SPEC B9 [2.26]-[2.31]
    width_m: 0.08                   # d = c
    height_m: 0.06
    t3_s: 0.15                      # T_3
    front_height_m: 0.015           # b
    front_min_m: 0.02
    min_speed_m_s: 0.01
  clock:                            # SPEC C2-C4 [3.9][3.10]
    tau_m3_per_s: 2.0e-4            # tau
    span_m3_per_s: 1.0e-3
    rest_rate: 0.3
    worked_rate: 1.5
    smoothing_s: 0.25
    transition_probability: 0.3
  recognition:                      # the visitor's motion (docs/player-model.md, "Recognising the motion")
    window_s: 1.2                   # sliding window, s
    rest_accel_m_s2: 1.0            # pan acceleration RMS below this: no swing or circle
    circle_ratio: 0.35              # minor / major principal variance at or above this: a circle
    loud_accel_m_s2: 3.0            # |a| above this is loud (bursts)
    quiet_s: 0.25                   # quiet this long on both sides of a burst
    burst_max_s: 0.5                # a jerk's burst is at most this long
    jerk_crest: 2.2                 # ... and its peak at least this many window RMS
    jerk_hold_s: 2.5                # a jerk stays recognised this long after its burst
    spatula_min_turns: 0.25         # net turns of the spatula about the axis in the window: a circle
    spatula_active_share: 0.6       # share of the window the spatula must be in the food
    spatula_min_radius_m: 0.03      # its angle counts only this far from the axis
  switching:                        # choosing the clip of a set (docs/player-model.md, "Choosing and switching")
    dwell_s: 0.3                    # a new best clip must win this long
    min_play_s: 1.0                 # a clip plays at least this long
    reach_s: 0.5                    # set transitions on the cursor's path this far ahead
    fade_s: 0.4                     # cross-fade when none is in reach
    max_cost: 2.0                   # set transitions dearer than this (noodle diameters) are never taken
