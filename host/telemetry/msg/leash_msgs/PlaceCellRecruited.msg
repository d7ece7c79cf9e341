# leash_msgs/PlaceCellRecruited: a place-cell/orientation couple was recruited.
# Topic rt/leash/place_cell_recruited, reliable, keep-last 256, transient-local.
std_msgs/Header header
int32 place_cell
float32 heading                  # orientation the couple starts with, rad
int32 active_context
