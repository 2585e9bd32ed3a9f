cmake_minimum_required(VERSION 3.8)
project(reflex_nav_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/CircleObstacle.msg"
  "msg/CircleObstacleArray.msg"
  "msg/SegmentObstacle.msg"
  "msg/SegmentObstacleArray.msg"
  "msg/StepCommand.msg"
  "msg/LearningEvent.msg"
  "msg/FollowPathSendGoal.msg"
  "msg/FollowPathCancelGoal.msg"
  DEPENDENCIES builtin_interfaces geometry_msgs nav_msgs std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
