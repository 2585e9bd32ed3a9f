# Straight obstacles the robot perceives right now, in header.frame_id.
std_msgs/Header header
SegmentObstacle[] segments
