# How far path_follower has come along its current path (published as `follow_progress`).

std_msgs/Header header
float64 fraction_complete       # arc length covered over path length [0..1]
float64 cross_track_error_m     # signed distance from the path, left of it positive (REP 103) [m]
float64 distance_remaining_m    # arc length still to go [m]
bool active                     # a path is being followed
bool done                       # the end of the current path was reached and the robot was stopped
