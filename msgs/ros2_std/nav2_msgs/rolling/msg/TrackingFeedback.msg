# nav2_msgs/msg/TrackingFeedback (navigation2 `main`, Rolling only).
std_msgs/Header header
# Positive: the robot is to the left of the path.
float32 position_tracking_error
# Positive: the robot's heading is rotated to the right of the path direction.
float32 heading_tracking_error
uint32 current_path_index
geometry_msgs/PoseStamped robot_pose
float32 distance_to_goal
float32 speed
float32 remaining_path_length
