# geometry_msgs/Pose2D, as ROS 2 defines it. Topic rt/leash/true_pose (the simulator's true pose).
float64 x
float64 y
float64 theta
