#pragma once
// hal::Camera on a V4L2 webcam through OpenCV's capture (cv::VideoCapture with cv::CAP_V4L2). A capture thread
// waits for each frame (the control loop must not), converts it to GrayImage (gray_conversion.hpp) and hands it
// over; read() delivers each frame once (CameraFrameLatch).
//
// Stamp: when the capture returned the frame, on the clock's CLOCK_MONOTONIC (V4L2's own buffer stamp is not
// exposed by OpenCV); the pan angle is the pan servo's at read(): the controller's sweep uses a frame only once
// the servo has arrived and stands, so the two agree for every frame it uses.
//
// Status: ok for a new frame; stale when none came since the last read; fault when the capture failed (device
// lost, unplugged): the thread stops, and the device stays faulted until the runtime restarts.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/videoio.hpp>

#include "firmware/io/gray_image.hpp"
#include "hal/camera.hpp"
#include "hal/camera_frame_latch.hpp"
#include "hal/clock.hpp"
#include "hal/linux/v4l2_camera_device.hpp"
#include "hal/pan_servo.hpp"

namespace leash::hal {

struct V4l2CameraParameters {
  int width_px = 640;        ///< asked of the driver; 4:3 keeps the field of view (gray_conversion.hpp)
  int height_px = 480;
  double frame_rate_hz = 15.0;
};

class V4l2Camera final : public V4l2CameraDevice {
 public:
  /// The clock must outlive the camera.
  V4l2Camera(std::string device, const Clock& clock, const V4l2CameraParameters& parameters = {});
  ~V4l2Camera() override;
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  void attach_pan_servo(PanServo& pan_servo) noexcept override { pan_servo_ = &pan_servo; }
  std::string open() override;
  Sample<CameraFrame> read() noexcept override;
  std::uint64_t captured() const noexcept override { return captured_.load(); }
  std::uint64_t unconvertible() const noexcept override { return unconvertible_.load(); }
  std::string problem() const override;

 private:
  void capture();

  std::string device_;
  const Clock& clock_;
  PanServo* pan_servo_ = nullptr;
  V4l2CameraParameters parameters_;
  cv::VideoCapture capture_;
  // Three images: the capture thread fills `filling_`, the newest whole one waits in `ready_`, the one on loan to
  // the controller is `delivered_`; indices into images_, swapped under mutex_.
  std::array<GrayImage, 3> images_{};
  int filling_ = 0;
  int ready_ = 1;
  int delivered_ = 2;
  bool fresh_ = false;        ///< guarded by mutex_: ready_ holds a frame not yet delivered
  double ready_stamp_s_ = 0.0;  ///< guarded by mutex_
  mutable std::mutex mutex_;
  std::string problem_;       ///< guarded by mutex_
  std::atomic<bool> failed_{false};
  std::atomic<bool> quit_{false};
  std::atomic<std::uint64_t> captured_{0};
  std::atomic<std::uint64_t> unconvertible_{0};
  CameraFrameLatch latch_;
  double last_stamp_s_ = 0.0;
  std::thread thread_;
};

}  // namespace leash::hal
