# A world with a mistake for leash_sil to report: block B's colour has two components.
version: 1
room: {width_m: 6.0, depth_m: 6.0, wall_height_m: 1.5}
robot_start: {x_m: 3.0, y_m: 3.0, heading_deg: 90}
blocks:
  - {name: P, colour: [255, 255, 255], x_m: 3.0, y_m: 5.0, height_m: 0.25}
  - {name: B, colour: [0, 0], x_m: 4.8, y_m: 1.0, height_m: 0.25}
