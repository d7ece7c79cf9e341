# sensor_msgs/Joy, as ROS 2 defines it. Topics rt/leash/joy and rt/leash/remote_joy.
std_msgs/Header header
float32[] axes
int32[] buttons
