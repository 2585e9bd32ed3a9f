# One on-line learning update of the path-finder, for logs (one per learning step).

std_msgs/Header header
# Number of learning steps since learning was switched on.
uint64 step_index
# Robot position before and after the step (m).
geometry_msgs/Point start
geometry_msgs/Point end
# Input signals X(t-1): ia, r1, r2, r3, r4.
float64[5] signals
# Outputs of the stochastic step generator.
float64[2] output
# Reinforcement z(t) (eqs. 5-6).
float64 reinforcement
# Critic's prediction for X(t-1) (eq. 15).
float64 prediction
# Heuristic reinforcement h(t) (eq. 16-17).
float64 heuristic_reinforcement
# Exploration width sigma (eqs. 19-20).
float64 sigma
# Shortest distance from the step's segment to an obstacle or wall (m).
float64 clearance
bool collision
bool goal_reached
# On-line learning episode (one goal), 1 for the first since learning was switched on.
uint64 episode
# Its phase (Fig. 5 across episodes): best, deterministic, stochastic or probation.
string phase
# What the learner did at this step (an episode's end and score, a promotion of the
# candidate to best model, a return to the best model), or empty.
string note
