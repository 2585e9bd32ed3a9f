# A FollowPath cancel_goal request as the node took it (action_msgs/srv/CancelGoal's
# goal_info: a zero id and stamp cancel all goals). Logged so that a run driven by the
# action replays.
uint8[16] goal_id
builtin_interfaces/Time stamp
