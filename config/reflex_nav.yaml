# ROS 2 parameters of `reflex-nav node` (pass with --ros-args --params-file config/reflex_nav.yaml).
# Distances in metres, times in seconds. Read-only ones can be set here or with -p only.
reflex_nav:
  ros__parameters:
    model_path: config/models/paper.yaml   # read-only; the shipped model
    save_model_path: ""                    # ~/save_model target; "" = beside model_path, .learned.yaml
    frame_id: map                          # poses, goals, plans and obstacles must be in this frame
    base_frame_id: base_link               # header frame of cmd_vel when cmd_vel_stamped
    units_per_metre: 1.0                   # model workspace units per metre
    control_rate_hz: 20.0                  # read-only; at most this many steps per second
    max_speed: 0.5                         # m/s
    max_angular_speed: 1.5                 # rad/s (differential drive)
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
    room: [0.0, 0.0, 10.0, 10.0]           # m; walls for clearance and collisions
    service_mapping: auto                  # read-only; auto | fastrtps | cyclonedds | both
    use_sim_time: false                    # read-only; simulated time is not supported
    safety_shield: true                    # never command a motion closer than safety_margin to an obstacle or wall
    safety_margin: 0.2                     # m
    safety_ttc_s: 1.0                      # s; speed scaled down in proportion under this time to collision (0: never)
    failure_tolerance: 2.0                 # s; FollowPath aborts after the shield holds (106) or the pose is missing (102) this long
