# reflex-nav in Nav2 in controller_server's place: the sections of nav2_params.yaml that
# change (docs/nav2.md, "The recipe"). Merge them into your nav2_params.yaml: drop its
# `controller_server:` section and keep `local_costmap:` (here as in nav2_bringup's Jazzy
# file); every other section stays as it is. launch/nav2_controller.launch.py reads this
# file the way nav2_bringup does (RewrittenYaml, root key = the namespace).
# tests/colcon_package.rs loads it as it is.

reflex_nav:
  ros__parameters:
    # Brought up by lifecycle_manager_navigation, bonded like controller_server.
    managed: true
    goal_topics_when_managed: false   # only FollowPath moves the robot (goal_pose, plan: Nav2's)
    bond_heartbeat_period: 0.1
    follow_path_layout: jazzy         # Jazzy and Kilted; `rolling` for Nav2 from main
    # Frames: FollowPath paths come in the planner's frame (global_costmap's, map) and are
    # not transformed, so the node works in it; the pose is map -> base_link from TF, and
    # the local costmap (odom) is moved into map through TF.
    global_frame: map
    robot_base_frame: base_link
    pose_source: tf
    transform_tolerance: 0.5
    # Obstacles: the standalone local_costmap's grid (remapped to local_costmap/costmap).
    obstacle_source: costmap
    costmap_occupied_threshold: 100   # lethal cells only: the body is added below
    costmap_unknown_is_occupied: false
    robot_radius: 0.22                # as local_costmap's robot_radius
    room: []                          # no paper room: only perceived walls
    require_obstacles: true
    # The base (velocity_smoother limits what goes on to the robot).
    drive: differential
    max_speed: 0.5
    max_angular_speed: 1.5
    cmd_vel_stamped: false            # true with Nav2's enable_stamped_cmd_vel (Kilted default)
    control_rate_hz: 20.0             # controller_server's controller_frequency
    subgoal_tolerance: 0.3
    stuck_timeout_s: 10.0
    safety_shield: true
    safety_margin: 0.1
    safety_ttc_s: 1.0
    failure_tolerance: 0.3            # as controller_server's failure_tolerance

# Nav2's local costmap without controller_server: nav2_costmap_2d's standalone node,
# launched as local_costmap in namespace local_costmap (the names controller_server gives
# it), so this section keeps nav2_bringup's layout.
local_costmap:
  local_costmap:
    ros__parameters:
      update_frequency: 5.0
      publish_frequency: 2.0
      global_frame: odom
      robot_base_frame: base_link
      rolling_window: true
      width: 3
      height: 3
      resolution: 0.05
      robot_radius: 0.22
      plugins: ["voxel_layer", "inflation_layer"]
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        cost_scaling_factor: 3.0
        inflation_radius: 0.70
      voxel_layer:
        plugin: "nav2_costmap_2d::VoxelLayer"
        enabled: True
        publish_voxel_map: True
        origin_z: 0.0
        z_resolution: 0.05
        z_voxels: 16
        max_obstacle_height: 2.0
        mark_threshold: 0
        observation_sources: scan
        scan:
          topic: /scan
          max_obstacle_height: 2.0
          clearing: True
          marking: True
          data_type: "LaserScan"
          raytrace_max_range: 3.0
          raytrace_min_range: 0.0
          obstacle_max_range: 2.5
          obstacle_min_range: 0.0
      always_send_full_costmap: True

# For a navigation launch that reads node_names from this file. nav2_bringup's
# navigation_launch.py does not: it sets node_names from its own lifecycle_nodes list, where
# the same change is made (docs/nav2.md). local_costmap is not here: it has no bond, so
# launch/nav2_controller.launch.py gives it a lifecycle manager of its own.
lifecycle_manager_navigation:
  ros__parameters:
    autostart: true
    bond_timeout: 4.0
    node_names: ["reflex_nav", "smoother_server", "planner_server", "route_server",
                 "behavior_server", "velocity_smoother", "collision_monitor",
                 "bt_navigator", "waypoint_follower", "docking_server"]
