# A circular obstacle, in the frame of the enclosing CircleObstacleArray's header.

# Centre of the disc (m); z is ignored.
geometry_msgs/Point center
# Radius of the disc (m); must be > 0.
float64 radius
# Velocity of the centre (m/s); all zero for a static obstacle or when unknown.
geometry_msgs/Vector3 velocity
