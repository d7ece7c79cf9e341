// The varied teacher (TeacherVariability): a threshold and a reaction time drawn per correction, a trembling hand;
// and without it, the scripted teacher exactly as it was.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "firmware/common/angles.hpp"
#include "sim/teacher/heading_teacher.hpp"

using namespace leash;
using namespace leash::sim;

namespace {

constexpr double kStepS = 0.01;

struct DrivenRun {
  std::uint32_t corrections = 0;
  std::uint64_t axis_hash = 14695981039346656037ULL;  ///< FNV-1a over every axis's bits
};

/// A robot drifting clockwise at 0.3 rad/s and turned by the teacher's axis, toward a wanted heading that steps by
/// 1.3 rad every 20 s: closed loop, so every correction's start, hold and release show in the axes.
DrivenRun drifting_robot(HeadingTeacher& teacher) {
  DrivenRun run;
  float heading_rad = 0.0F;
  for (int step = 0; step < 6000; ++step) {
    const float desired_rad = wrap_to_two_pi(1.3F * static_cast<float>(step / 400));
    const float axis = teacher.turn_axis(heading_rad, desired_rad, 0.05 * step);
    heading_rad = wrap_to_two_pi(heading_rad + 0.05F * (1.2F * axis - 0.3F));
    run.axis_hash = (run.axis_hash ^ std::bit_cast<std::uint32_t>(axis)) * 1099511628211ULL;
  }
  run.corrections = teacher.corrections();
  return run;
}

/// What one probed correction showed: the threshold and reaction time drawn for it, and how it went.
struct ProbedCorrection {
  float correct_above_rad = 0.0F;
  float reaction_time_s = 0.0F;
  bool quiet_below_threshold = true;  ///< no deflection while the error was just under the threshold
  double waited_s = -1.0;             ///< from the error first beyond the threshold to the first deflection
  float axis = 0.0F;                  ///< the first deflection
};

/// Holds the heading 0.01 rad under the drawn threshold for longer than the drawn reaction time, then 0.01 rad
/// beyond it until the teacher deflects, then aligned, which ends the correction. `time_s` runs on.
ProbedCorrection probe_correction(HeadingTeacher& teacher, double& time_s) {
  ProbedCorrection probe{teacher.correct_above_rad(), teacher.reaction_time_s()};
  const double quiet_until_s = time_s + probe.reaction_time_s + 0.5;
  for (; time_s < quiet_until_s; time_s += kStepS) {
    probe.quiet_below_threshold &= teacher.turn_axis(0.0F, probe.correct_above_rad - 0.01F, time_s) == 0.0F;
  }
  const double wrong_from_s = time_s;
  for (; time_s < wrong_from_s + 5.0 && probe.axis == 0.0F; time_s += kStepS) {
    probe.axis = teacher.turn_axis(0.0F, probe.correct_above_rad + 0.01F, time_s);
    if (probe.axis != 0.0F) probe.waited_s = time_s - wrong_from_s;
  }
  teacher.turn_axis(0.0F, 0.0F, time_s);  // aligned: released
  time_s += kStepS;
  return probe;
}

std::vector<ProbedCorrection> probe_corrections(HeadingTeacher& teacher, int count) {
  std::vector<ProbedCorrection> probes;
  double time_s = 0.0;
  for (int i = 0; i < count; ++i) probes.push_back(probe_correction(teacher, time_s));
  return probes;
}

HeadingTeacherParameters varied(std::uint64_t seed) {
  HeadingTeacherParameters parameters;
  parameters.variability = TeacherVariability{.seed = seed};
  return parameters;
}

/// Whether `values` fall within [min, max] and leave none of its tenths empty.
bool inside_and_covering(const std::vector<float>& values, const DrawRange& range) {
  std::vector<int> tenths(10, 0);
  for (const float value : values) {
    if (value < range.min || value > range.max) return false;
    ++tenths[std::min(9, static_cast<int>(10.0F * (value - range.min) / (range.max - range.min)))];
  }
  return std::ranges::none_of(tenths, [](int count) { return count == 0; });
}

}  // namespace

// Measured with the teacher before TeacherVariability existed (commit fcc04b1): the scripted teacher must stay it,
// bit for bit, for every existing result to stay.
TEST_CASE("without variability the teacher is the scripted one, axis for axis") {
  HeadingTeacher teacher;
  const DrivenRun run = drifting_robot(teacher);
  CHECK(run.corrections == 69);
  CHECK(run.axis_hash == 0x02b6c4e01135749aULL);
  CHECK(teacher.correct_above_rad() == HeadingTeacherParameters{}.correct_above_rad);
  CHECK(teacher.reaction_time_s() == HeadingTeacherParameters{}.reaction_time_s);
}

TEST_CASE("the varied teacher draws each correction's threshold and reaction time within their ranges, covering them") {
  HeadingTeacher teacher(varied(3));
  const std::vector<ProbedCorrection> probes = probe_corrections(teacher, 400);
  std::vector<float> thresholds_rad;
  std::vector<float> reaction_times_s;
  for (const ProbedCorrection& probe : probes) {
    thresholds_rad.push_back(probe.correct_above_rad);
    reaction_times_s.push_back(probe.reaction_time_s);
  }
  const TeacherVariability ranges;
  CHECK(inside_and_covering(thresholds_rad, ranges.correct_above_rad));
  CHECK(inside_and_covering(reaction_times_s, ranges.reaction_time_s));
  CHECK(teacher.corrections() == 400);
}

TEST_CASE("a varied correction starts neither under its drawn threshold nor before its drawn reaction time") {
  HeadingTeacher teacher(varied(5));
  for (const ProbedCorrection& probe : probe_corrections(teacher, 200)) {
    CAPTURE(probe.correct_above_rad, probe.reaction_time_s, probe.waited_s);
    CHECK(probe.quiet_below_threshold);
    CHECK(probe.waited_s >= probe.reaction_time_s - 1e-6);
    CHECK(probe.waited_s < probe.reaction_time_s + kStepS + 1e-6);  // and not later than the step after it
    CHECK(probe.axis > 0.0F);  // the tremor (+-0.087) never turns the 0.8 deflection the wrong way
  }
}

TEST_CASE("the same seed gives the same varied teacher, another seed another") {
  auto draws = [](std::uint64_t seed) {
    HeadingTeacher teacher(varied(seed));
    std::vector<float> values;
    for (const ProbedCorrection& probe : probe_corrections(teacher, 20)) {
      values.insert(values.end(), {probe.correct_above_rad, probe.reaction_time_s, probe.axis});
    }
    return values;
  };
  CHECK(draws(7) == draws(7));
  CHECK(draws(7) != draws(8));
  auto axes = [](std::uint64_t seed) {
    HeadingTeacher teacher(varied(seed));
    return drifting_robot(teacher).axis_hash;
  };
  CHECK(axes(7) == axes(7));
  CHECK(axes(7) != axes(8));
}

TEST_CASE("the varied teacher's hand trembles by the joystick noise around the deflection, within the axis range") {
  auto held_axes = [](float joystick_noise) {
    HeadingTeacherParameters parameters = varied(11);
    parameters.variability->joystick_noise = joystick_noise;
    parameters.variability->reaction_time_s = {0.0F, 0.0F};  // deflect at once: every step below is held
    HeadingTeacher teacher(parameters);
    std::vector<float> axes;
    for (int step = 0; step < 2000; ++step) axes.push_back(teacher.turn_axis(0.0F, 1.5F, kStepS * step));
    return axes;
  };
  const std::vector<float> axes = held_axes(0.05F);
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (const float axis : axes) {
    sum += axis;
    sum_of_squares += static_cast<double>(axis) * axis;
  }
  const double mean = sum / static_cast<double>(axes.size());
  const double stddev = std::sqrt(sum_of_squares / static_cast<double>(axes.size()) - mean * mean);
  CHECK_THAT(mean, Catch::Matchers::WithinAbs(HeadingTeacherParameters{}.deflection, 0.005));
  CHECK_THAT(stddev, Catch::Matchers::WithinAbs(0.05, 0.005));
  // A shaking hand still cannot push the stick past its end.
  const std::vector<float> shaking = held_axes(1.0F);
  CHECK(std::ranges::all_of(shaking, [](float axis) { return axis >= -1.0F && axis <= 1.0F; }));
  CHECK(std::ranges::count(shaking, 1.0F) > 0);
}
