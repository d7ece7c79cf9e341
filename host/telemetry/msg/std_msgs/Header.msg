# std_msgs/Header, as ROS 2 defines it.
builtin_interfaces/Time stamp
string frame_id
