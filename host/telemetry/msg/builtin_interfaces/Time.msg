# builtin_interfaces/Time, as ROS 2 defines it: a time since the epoch (leash: the controller's clock).
int32 sec
uint32 nanosec
