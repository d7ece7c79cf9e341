# The detour world: the default world (fig4.yaml) with an occasional obstacle O on the way from P to B, standing
# in the room in about half the rounds (presence 0.5, drawn per round from the run's seed). With it there, the
# teacher leads the robot around it; without it, straight on to B. The place and the gripper state are the same
# both ways, so only the ultrasonic sensor tells the two apart: a context on (place, obstacle ahead, big object)
# must change the winning couple, the paper's Fig. 1 situation. Format: docs/world-format.md.
version: 1

room:
  width_m: 6.0
  depth_m: 6.0
  wall_height_m: 1.5
  wall_gray: 150
  floor_gray: 90
  ceiling_gray: 200

# At the centre, facing north (towards P).
robot_start:
  x_m: 3.0
  y_m: 3.0
  heading_deg: 90

# Three or four pictures per wall, of different sizes and heights and with bare wall between them, so that
# no two places in the room see the same panorama. along_m runs from the wall's left end seen from inside.
pictures:
  # north wall (left end: west)
  - {wall: north, along_m: 0.3, width_m: 1.0, bottom_m: 0.40, height_m: 0.80, seed: 101}
  - {wall: north, along_m: 1.7, width_m: 0.8, bottom_m: 0.50, height_m: 0.90, seed: 102}
  - {wall: north, along_m: 3.2, width_m: 1.2, bottom_m: 0.30, height_m: 0.70, seed: 103}
  - {wall: north, along_m: 4.9, width_m: 0.8, bottom_m: 0.45, height_m: 0.85, seed: 104}
  # east wall (left end: north)
  - {wall: east, along_m: 0.5, width_m: 1.3, bottom_m: 0.35, height_m: 0.90, seed: 201}
  - {wall: east, along_m: 2.4, width_m: 0.9, bottom_m: 0.50, height_m: 0.70, seed: 202}
  - {wall: east, along_m: 4.0, width_m: 1.1, bottom_m: 0.30, height_m: 1.00, seed: 203}
  # south wall (left end: east)
  - {wall: south, along_m: 0.2, width_m: 0.9, bottom_m: 0.40, height_m: 0.70, seed: 301}
  - {wall: south, along_m: 1.6, width_m: 1.1, bottom_m: 0.30, height_m: 0.90, seed: 302}
  - {wall: south, along_m: 3.3, width_m: 0.7, bottom_m: 0.55, height_m: 0.75, seed: 303}
  - {wall: south, along_m: 4.6, width_m: 1.0, bottom_m: 0.35, height_m: 0.80, seed: 304}
  # west wall (left end: south)
  - {wall: west, along_m: 0.4, width_m: 1.0, bottom_m: 0.45, height_m: 0.80, seed: 401}
  - {wall: west, along_m: 2.2, width_m: 1.2, bottom_m: 0.30, height_m: 0.90, seed: 402}
  - {wall: west, along_m: 4.3, width_m: 0.9, bottom_m: 0.40, height_m: 1.00, seed: 403}

# 0.25 m high: lower than the camera (0.3 m), so the walls stay visible above them.
blocks:
  - {name: P, colour: [255, 255, 255], x_m: 3.0, y_m: 5.0, size_x_m: 0.3, size_y_m: 0.3, height_m: 0.25}
  - {name: A, colour: [220, 40, 40], x_m: 1.0, y_m: 2.5, size_x_m: 0.3, size_y_m: 0.3, height_m: 0.25}
  - {name: B, colour: [40, 70, 220], x_m: 4.8, y_m: 1.0, size_x_m: 0.3, size_y_m: 0.3, height_m: 0.25}
  # Across the way the robot drives from the via point north-east of P down to B.
  - {name: O, colour: [120, 120, 120], x_m: 4.45, y_m: 2.7, size_x_m: 0.5, size_y_m: 0.3, height_m: 0.25, presence: 0.5}

# The teacher's routes for pick-and-place: the way to each drop block is kept apart from the way back, as in the
# paper's Fig. 1, so that only the blocks are decision points: at P, turn left for A with a small object, right
# for B with a big one; at A and B, turn back toward P once the object is dropped. Both ways back meet south of
# P and arrive from the south, where the robot starts.
routes:
  - {from: P, to: A, via: [{x_m: 1.3, y_m: 4.2}]}
  - {from: A, to: P, via: [{x_m: 2.4, y_m: 2.9}, {x_m: 3.0, y_m: 3.6}]}
  - {from: P, to: B, via: [{x_m: 4.6, y_m: 4.3}]}
  - {from: B, to: P, via: [{x_m: 3.6, y_m: 2.2}, {x_m: 3.0, y_m: 3.6}]}
