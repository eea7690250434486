# Sources of the follow layer.
# (follower.cpp and telemetry.cpp join this list when the trajectory layer is on main.)
