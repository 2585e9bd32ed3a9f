# One step of the reactive path-finder (Millan & Torras 1992), published every control tick.

# Following the path-finder's deterministic units.
uint8 MODE_DETERMINISTIC=0
# Learning on line: stochastic units, AS rule and critic.
uint8 MODE_LEARNING=1
# Robot held still (zero twist); reason says why.
uint8 MODE_STOPPED=2
# Within goal tolerance of the final goal (zero twist).
uint8 MODE_GOAL_REACHED=3
# Still stepping, but no progress for stuck_timeout_s: a global planner should replan.
uint8 MODE_STUCK=4

# Stamp of the pose the step was computed from; frame_id is the node's frame.
std_msgs/Header header
# Where the step ends (m).
geometry_msgs/Point target
# Step displacement target - robot (m); z is 0.
geometry_msgs/Vector3 displacement
# The five input signals: ia, r1, r2, r3, r4 (eqs. 2, 28-40).
float64[5] signals
# The network's raw outputs y1 (along the robot-goal line), y2 (to its left), in [-1, 1].
float64[2] output
# Current subgoal (m): a plan waypoint, or the goal.
geometry_msgs/Point subgoal
# Index of the subgoal in the plan (0 when following a plain goal) and number of waypoints.
uint32 subgoal_index
uint32 subgoal_count
# Reinforcement z of the last step (eqs. 5-6), in [-1, 1]; 0 before the first.
float64 reinforcement
# One of the MODE_* constants.
uint8 mode
# Human-readable reason for the mode ("" when nothing to report).
string reason
