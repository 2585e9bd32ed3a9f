# A straight obstacle (a wall, a box's side), in the frame of the enclosing
# SegmentObstacleArray's header: the points within radius of the segment a-b.

# Ends of the segment (m); z is ignored.
geometry_msgs/Point a
geometry_msgs/Point b
# Half the thickness (m); 0 for a thin wall.
float64 radius
