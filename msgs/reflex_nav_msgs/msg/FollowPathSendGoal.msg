# A nav2_msgs/action/FollowPath goal as the node took it (send_goal's request: the goal id
# and the goal; a Rolling goal without its path_handler_id). The node logs it so that a run
# driven by the action replays (`reflex-nav replay`).
uint8[16] goal_id
nav_msgs/Path path
string controller_id
string goal_checker_id
string progress_checker_id
