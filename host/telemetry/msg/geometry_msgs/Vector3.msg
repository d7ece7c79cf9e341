# geometry_msgs/Vector3, as ROS 2 defines it.
float64 x
float64 y
float64 z
