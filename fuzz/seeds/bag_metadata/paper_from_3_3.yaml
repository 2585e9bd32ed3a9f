rosbag2_bagfile_information:
  version: 8
  storage_identifier: mcap
  duration:
    nanoseconds: 1100000000
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  message_count: 45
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
    message_count: 11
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
    message_count: 11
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
    message_count: 11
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
    message_count: 11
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
  - paper_from_3_3_0.mcap
  files:
  - path: paper_from_3_3_0.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
    duration:
      nanoseconds: 1100000000
    message_count: 45
  custom_data:
    reflex_nav.base_frame_id: '''base_link'''
    reflex_nav.cmd_vel_stamped: 'false'
    reflex_nav.control_rate_hz: '10.0'
    reflex_nav.drive: '''holonomic'''
    reflex_nav.dropped_messages: '0'
    reflex_nav.frame_id: '''map'''
    reflex_nav.learning: 'false'
    reflex_nav.log_path: ''''''
    reflex_nav.max_angular_speed: '1.5'
    reflex_nav.max_speed: '5.0'
    reflex_nav.model_path: '''config/models/paper.yaml'''
    reflex_nav.obstacles_timeout_s: '0.0'
    reflex_nav.pose_timeout_s: '0.5'
    reflex_nav.require_obstacles: 'true'
    reflex_nav.room: '[0.0, 0.0, 10.0, 10.0]'
    reflex_nav.save_model_path: ''''''
    reflex_nav.seed: '0'
    reflex_nav.service_mapping: '''auto'''
    reflex_nav.stuck_timeout_s: '10.0'
    reflex_nav.subgoal_tolerance: '0.3'
    reflex_nav.units_per_metre: '1.0'
    reflex_nav.use_sim_time: 'false'
    reflex_nav.version: ''''''
  ros_distro: reflex-nav
