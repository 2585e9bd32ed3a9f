# ROS 2 parameters of `reflex-nav node` (pass with --ros-args --params-file config/reflex_nav.yaml).
# Distances in metres, times in seconds. Read-only ones can be set here or with -p only.
reflex_nav:
  ros__parameters:
    model_path: config/models/general.yaml # read-only; the default model (paper.yaml: the paper's)
    save_model_path: ""                    # ~/save_model target; "" = beside model_path, .learned.yaml
    frame_id: map                          # poses, goals, plans and obstacles must be in this frame
    base_frame_id: base_link               # header frame of cmd_vel when cmd_vel_stamped
    units_per_metre: 1.0                   # model workspace units per metre
    control_rate_hz: 20.0                  # read-only; at most this many steps per second
    max_speed: 0.5                         # m/s
    max_angular_speed: 1.5                 # rad/s (differential drive)
    max_accel: 0.0                         # m/s^2 speeding up; 0: unlimited (a robot: its own limit)
    max_decel: 0.0                         # m/s^2 slowing down; 0: unlimited
    max_angular_accel: 0.0                 # rad/s^2; 0: unlimited
    heading_time_constant_s: 0.25          # differential: omega = heading error / this, capped
    rotate_to_heading_min_angle: 0.785     # differential: turn in place from this heading error (rad)
    drive: holonomic                       # holonomic | differential
    cmd_vel_stamped: false                 # read-only; TwistStamped instead of Twist
    pose_timeout_s: 0.5                    # older pose => zero twist, mode stopped
    require_obstacles: true                # stop until an obstacle message has arrived
    obstacles_timeout_s: 0.0               # older obstacles => stop (0: any age)
    learning: false                        # on-line learning (also ~/set_learning)
    version: ""                            # read-only; learning-rule version "B,E"; "" = the model's
    seed: 0                                # read-only; seed of the stochastic units
    subgoal_tolerance: 0.3                 # m; plan waypoints count as reached within this
    stuck_timeout_s: 10.0                  # no progress this long => mode stuck (0: never)
    log_path: ""                           # read-only; MCAP log ("" = none)
    room: [0.0, 0.0, 10.0, 10.0]           # m; walls for clearance and collisions; [] = none (only perceived walls)
    service_mapping: auto                  # read-only; auto | fastrtps | cyclonedds | both
    use_sim_time: false                    # read-only; true: time from /clock (stamps, timeouts, watchdog)
    # On a robot (docs/node.md, "TF and laser"): global_frame and robot_base_frame are
    # Nav2's names for frame_id and base_frame_id (either name sets the same value).
    pose_source: topic                     # read-only; topic (pose, odom) | tf (frame_id -> base_frame_id)
    transform_tolerance: 0.5               # s; an older transform stops the robot
    obstacle_source: topic                 # read-only; topic (obstacles) | scan (LaserScan) | costmap (OccupancyGrid) | several joined by + (both = topic+scan, all)
    robot_radius: 0.0                      # m; every obstacle grown and the room shrunk by it (0: the paper's point robot)
    footprint: "[]"                        # Nav2's "[[x, y], ...]" (m, robot frame); wins over robot_radius (circumscribed radius); "[]" = none
    scan_min_group_points: 5               # scan -> circles, obstacle_detector's defaults but the last two (docs/node.md, "Scan circles"):
    scan_max_group_distance: 0.1           # m
    scan_distance_proportion: 0.00628      # m per m of range
    scan_max_split_distance: 0.2           # m
    scan_max_merge_separation: 0.2         # m
    scan_max_merge_spread: 0.2             # m
    scan_max_circle_radius: 1.0            # m (obstacle_detector: 0.6, under the paper's 0.75 obstacles)
    scan_radius_enlargement: 0.1           # m (obstacle_detector: 0.25); the scan's allowance: the body is robot_radius
    scan_track_match_distance: 0.3         # m; a scan's circle or wall this near a tracked one is that one
    scan_track_smoothing: 0.3              # weight of the newest scan in a tracked obstacle (1: no smoothing)
    scan_track_hold_s: 0.5                 # s; a tracked obstacle no scan sees is kept this long
    costmap_occupied_threshold: 100        # cells >= this are occupied (Nav2: 100 lethal, 99 inscribed)
    costmap_unknown_is_occupied: false     # unknown cells (-1) occupied (else free)
    costmap_max_circle_radius: 0.3         # m; smaller blobs are one circle, larger ones their outline (walls)
    online_sigma_initial: 0.2              # on-line learning: sigma when an exploring episode starts (not h-hat(0) = 0.5)
    online_sigma_max: 0.5                  # on-line learning: cap on sigma while exploring
    online_situation_radius: 0.25          # model units: starts and goals this close are one situation
    online_deterministic_episodes: 1       # failing deterministic episodes of a situation before it explores
    online_stochastic_episodes: 2          # exploring episodes without an acceptable path = a failed alternation
    online_probation_episodes: 20          # most episodes a candidate is tested before it becomes the best model
    online_learn_below_score: 0.5          # learn where the best model scores below this (0.5: collisions, step limits; 1: also non-qo goals)
    safety_shield: true                    # never command a motion closer than safety_margin to an obstacle or wall
    safety_margin: 0.2                     # m, beyond the robot's body (robot_radius, footprint)
    safety_ttc_s: 1.0                      # s; speed scaled down in proportion under this time to collision (0: never)
    failure_tolerance: 2.0                 # s; FollowPath aborts after the shield holds (106) or the pose is missing (102) this long
    follow_path_layout: jazzy              # FollowPath goal/feedback layout: jazzy (Jazzy/Kilted) | rolling (read-only)
