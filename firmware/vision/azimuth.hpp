#pragma once
// The "where" of a landmark: its direction in the compass frame, from the robot's heading, the camera pan and the
// landmark's pixel column.

namespace leash {

/// Compass-frame azimuth, in [0, 2 pi), of what the camera sees in pixel column x_px:
///   azimuth = wrap_to_two_pi(compass_heading + pan_angle - atan((x_px - cx_px) / f_px)),
/// with cx_px = (W - 1) / 2 the optical centre and f_px = GrayImage::focal_length_px() (pinhole model).
/// Angles are counter-clockwise positive (firmware/common/angles.hpp). Image columns grow to the right, which
/// is clockwise seen from above, so a point right of the centre has a smaller azimuth than the optical axis.
float pixel_azimuth_rad(float x_px, float compass_heading_rad, float pan_angle_rad);

}  // namespace leash
