rosbag2_bagfile_information:
  version: 8
  storage_identifier: mcap
  duration:
    nanoseconds: 1700000000
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  message_count: 69
  topics_with_message_count:
  - topic_metadata:
      name: /goal_pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 5
          reliability: 1
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 1
  - topic_metadata:
      name: /odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 5
          reliability: 2
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  - topic_metadata:
      name: /pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 5
          reliability: 2
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 17
  - topic_metadata:
      name: /obstacles
      type: reflex_nav_msgs/msg/CircleObstacleArray
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 5
          reliability: 2
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 17
  - topic_metadata:
      name: /plan
      type: nav_msgs/msg/Path
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 1
          reliability: 1
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  - topic_metadata:
      name: /step
      type: reflex_nav_msgs/msg/StepCommand
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 10
          reliability: 1
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 17
  - topic_metadata:
      name: /cmd_vel
      type: geometry_msgs/msg/Twist
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 10
          reliability: 1
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 17
  - topic_metadata:
      name: /reflex_nav/learning_events
      type: reflex_nav_msgs/msg/LearningEvent
      serialization_format: cdr
      offered_qos_profiles: |-
        - history: 1
          depth: 10
          reliability: 1
          durability: 2
          deadline:
            sec: 9223372036
            nsec: 854775807
          lifespan:
            sec: 9223372036
            nsec: 854775807
          liveliness: 1
          liveliness_lease_duration:
            sec: 9223372036
            nsec: 854775807
          avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - dynamic_from_1_2_0.mcap
  files:
  - path: dynamic_from_1_2_0.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
    duration:
      nanoseconds: 1700000000
    message_count: 69
  custom_data:
    reflex_nav.base_frame_id: '''base_link'''
    reflex_nav.cmd_vel_stamped: 'false'
    reflex_nav.control_rate_hz: '10.0'
    reflex_nav.drive: '''holonomic'''
    reflex_nav.dropped_messages: '0'
    reflex_nav.failure_tolerance: '2.0'
    reflex_nav.follow_path_layout: '''jazzy'''
    reflex_nav.frame_id: '''map'''
    reflex_nav.global_frame: '''map'''
    reflex_nav.learning: 'false'
    reflex_nav.log_path: ''''''
    reflex_nav.log_times: node processing
    reflex_nav.max_angular_speed: '1.5'
    reflex_nav.max_speed: '5.0'
    reflex_nav.model_path: '''config/models/paper.yaml'''
    reflex_nav.obstacle_source: '''topic'''
    reflex_nav.obstacles_timeout_s: '0.0'
    reflex_nav.online_deterministic_episodes: '1'
    reflex_nav.online_learn_below_score: '0.5'
    reflex_nav.online_probation_episodes: '20'
    reflex_nav.online_sigma_initial: '0.2'
    reflex_nav.online_sigma_max: '0.5'
    reflex_nav.online_situation_radius: '0.25'
    reflex_nav.online_stochastic_episodes: '2'
    reflex_nav.pose_source: '''topic'''
    reflex_nav.pose_timeout_s: '0.5'
    reflex_nav.require_obstacles: 'true'
    reflex_nav.robot_base_frame: '''base_link'''
    reflex_nav.room: '[0.0, 0.0, 10.0, 10.0]'
    reflex_nav.safety_margin: '0.2'
    reflex_nav.safety_shield: 'false'
    reflex_nav.safety_ttc_s: '1.0'
    reflex_nav.save_model_path: ''''''
    reflex_nav.scan_distance_proportion: '0.00628'
    reflex_nav.scan_max_circle_radius: '1.0'
    reflex_nav.scan_max_group_distance: '0.1'
    reflex_nav.scan_max_merge_separation: '0.2'
    reflex_nav.scan_max_merge_spread: '0.2'
    reflex_nav.scan_max_split_distance: '0.2'
    reflex_nav.scan_min_group_points: '5'
    reflex_nav.scan_radius_enlargement: '0.1'
    reflex_nav.seed: '0'
    reflex_nav.service_mapping: '''auto'''
    reflex_nav.stuck_timeout_s: '10.0'
    reflex_nav.subgoal_tolerance: '0.3'
    reflex_nav.transform_tolerance: '0.5'
    reflex_nav.units_per_metre: '1.0'
    reflex_nav.use_sim_time: 'false'
    reflex_nav.version: ''''''
  ros_distro: reflex-nav
