# leash_msgs/ModelState: the model's state after one control step (firmware/control/navigator.hpp).
# Topic rt/leash/model_state (ROS 2: /leash/model_state), best-effort, keep-last 1, volatile, 20 Hz.
std_msgs/Header header
uint32 place_cell_count          # recruited place cells (may exceed the activities' bound)
float32[<=256] place_cell_activities  # PC^R of the recruited cells
int32 raw_winner                 # argmax PC^R, -1 none
float32 raw_winner_activity
int32 winner                     # i_M after inhibition, -1 none
float32 winner_activity          # PC^I_{i_M}
float32 theta_d                  # desired orientation of the winner, rad
float32 heading                  # theta_cur, compass frame, rad
int32 active_context             # C^a, -1 none
int32 recognised_context         # the context known before recruitment, -1 none
uint32 active_context_inhibits   # place cells the active context inhibits, 0 without one
bool interaction                 # the teacher is correcting
bool obstacle_ahead
uint8 gripper                    # 0 open, 1 small object, 2 big object
float32 similarity               # S_{i_M}
float32 similarity_decreasing    # Delta S^B
float32 wrong_action             # D^W_{i_M}
int32 wrong_winner               # the couple detected wrong this step, -1 none
bool any_wrong
bool new_correction              # NC
bool context_changed             # C^C
float32 vigilance                # V
bool recruit_couple              # V^PC
float32 forward_speed            # m/s asked of the base
float32 turn_rate                # rad/s asked of the base
