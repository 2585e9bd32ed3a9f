# All obstacles the robot should avoid right now, in header.frame_id.
std_msgs/Header header
CircleObstacle[] obstacles
