# leash_msgs/ContextRecruited: a context was recruited.
# Topic rt/leash/context_recruited, reliable, keep-last 256, transient-local.
std_msgs/Header header
int32 context
int32 raw_winner
bool obstacle_ahead
uint8 gripper
