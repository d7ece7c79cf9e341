# geometry_msgs/Twist, as ROS 2 defines it. Topic rt/leash/cmd_vel.
geometry_msgs/Vector3 linear
geometry_msgs/Vector3 angular
