# leash_msgs/CorrectionPhase: one teacher interaction started or ended.
# Topic rt/leash/correction_phase, reliable, keep-last 256, transient-local.
std_msgs/Header header
bool started                     # true: started, false: ended
uint32 phase                     # 1-based; a start and its end carry the same number
int32 active_context
int32 winner
