# leash_msgs/LearningCounts: what the model recruited and refused since start.
# Topic rt/leash/learning_counts, reliable, keep-last 1, transient-local; sent when it changes.
std_msgs/Header header
uint32 place_cells
uint32 contexts
uint32 corrections
uint32 place_cells_full
uint32 too_few_landmarks
uint32 no_panorama
uint32 contexts_full
