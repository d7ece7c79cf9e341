// Benchmark (prints numbers; asserts nothing about time): the control step at full capacity without an image, with
// an image (its vision and the place cells' recognition of its landmarks), and with the image that completes a
// panorama (the place-cell update too); the same update done whole in one step, as before it was spread over the
// sweep; and the vision of one K-image panorama. Goals on the development machine (docs/benchmarks.md): a step
// without an image < 50 us median, the worst step < 2 ms p99, one panorama's vision < 5 ms median.
//
//   bench_controller [--iterations N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include "firmware/control/controller.hpp"
#include "tests/support/synthetic_network.hpp"
#include "tests/support/percentiles.hpp"
#include "tests/support/synthetic_images.hpp"

namespace {

using namespace leash;
using Clock = std::chrono::steady_clock;

/// Which statistic a goal bounds: the typical step, or the worst one but 1 in 100 (what a control period must hold).
enum class GoalOn { median, p99 };

void report(const char* what, std::vector<double>& samples_us, double goal_us, GoalOn on) {
  const leash::test::Percentiles s = leash::test::percentiles(samples_us);
  const bool p99 = on == GoalOn::p99;
  std::printf("%-46s n=%6zu  median %9.2f us  p99 %9.2f us  max %9.2f us  goal %s <= %.0f us  ratio %.3f\n", what,
              samples_us.size(), s.median, s.p99, s.max, p99 ? "p99" : "median", goal_us,
              (p99 ? s.p99 : s.median) / goal_us);
}

template <typename F>
double time_us(F&& work) {
  const auto start = Clock::now();
  work();
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

/// The measured step times, by kind of step.
struct StepTimes {
  std::vector<double> plain_us;       ///< no camera image
  std::vector<double> image_us;       ///< an image: its vision and the recognition of its landmarks
  std::vector<double> completing_us;  ///< the image that completes the panorama, and the place-cell update
  std::vector<double> whole_us;       ///< the whole panorama's place-cell update in one step (no spreading)
};

/// The teacher corrects 2 s out of every 10 s, so detection, contexts, inhibition and vigilance all work.
void set_input(NavigatorInput& input, int i) {
  input.time_s = 0.05 * (i + 1);
  const bool teaching = (i % 200) < 40;
  input.teacher = teaching ? TeacherTurn{true, 0.8F} : TeacherTurn{};
  input.heading_rad = wrap_to_two_pi(input.heading_rad + (teaching ? 0.04F : -0.01F));
  input.gripper = static_cast<GripperWidthClass>((i / 500) % 3);
}

constexpr int kStepsPerSweep = 20;  // 1 s sweeps at the 50 ms period

/// The Controller's way: one of the K images arrives every 3 steps; its landmarks are extracted and recognised in
/// that step, and the step of the last image also updates the place cells. The landmarks recognised are the
/// synthetic panorama's (the network was learned on those), split in K parts; the vision runs on a real image, as
/// the robot's would, so that each image step costs what it costs on the robot at full capacity.
void run_spread(Navigator<DefaultCapacity>& navigator, const Panorama<DefaultCapacity>& panorama,
                const std::vector<std::unique_ptr<GrayImage>>& images, int iterations, StepTimes& times) {
  LandmarkExtractor extractor;
  const PanSweepParameters sweep;
  const std::size_t image_count = sweep.angle_count;
  const std::size_t per_image = (panorama.size() + image_count - 1) / image_count;
  PanoramaBuilder<DefaultCapacity::landmarks_per_panorama> builder;
  BoundedVector<Landmark, kMaxLandmarksPerImage> image_landmarks;
  SlotViews<DefaultCapacity::landmarks_per_panorama> views;
  NavigatorInput input;
  input.range_m = 1.0F;
  for (int i = 0; i < iterations; ++i) {
    set_input(input, i);
    const int phase = i % kStepsPerSweep;
    const bool image_step = phase % 3 == 1 && static_cast<std::size_t>(phase / 3) < image_count;
    if (!image_step) {
      times.plain_us.push_back(time_us([&] { navigator.step(input, nullptr); }));
      continue;
    }
    const auto k = static_cast<std::size_t>(phase / 3);
    const bool completes = k + 1 == image_count;
    const double step_us = time_us([&] {
      if (k == 0) builder.begin();
      extractor.extract(*images[k], input.heading_rad, sweep.azimuths_rad[k] - input.heading_rad, image_landmarks);
      views.clear();
      for (std::size_t m = k * per_image; m < std::min(panorama.size(), (k + 1) * per_image); ++m) {
        const int slot = builder.add(panorama[m]);
        if (slot != kNone) views.put(static_cast<std::size_t>(slot), panorama[m].view);
      }
      navigator.recognise_landmarks(views);
      navigator.step(input, completes ? &builder.landmarks() : nullptr, &builder.slots());
    });
    (completes ? times.completing_us : times.image_us).push_back(step_us);
  }
}

/// Not spread: the whole panorama recognised in the step that receives it, once per sweep.
void run_whole(Navigator<DefaultCapacity>& navigator, const Panorama<DefaultCapacity>& panorama, int iterations,
               StepTimes& times) {
  NavigatorInput input;
  input.range_m = 1.0F;
  for (int i = 0; i < iterations; ++i) {
    set_input(input, i);
    if (i % kStepsPerSweep == kStepsPerSweep - 1) {
      times.whole_us.push_back(time_us([&] { navigator.step(input, &panorama); }));
    } else {
      navigator.step(input, nullptr);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int iterations = 20000;
  CLI::App app{"the controller's step cost at full capacity"};
  app.add_option("--iterations", iterations, "control steps per measurement")->check(CLI::Range(100, 10000000));
  CLI11_PARSE(app, argc, argv);

  using Full = DefaultCapacity;
  leash::test::NetworkRecipe recipe;
  recipe.place_cells = Full::place_cells;
  recipe.distinct_views = Full::landmark_prototypes;
  recipe.contexts = Full::contexts;
  auto learned = std::make_unique<Network<Full>>();
  if (!leash::test::learn_synthetic(*learned, recipe)) {
    std::fprintf(stderr, "could not fill the network to capacity\n");
    return 1;
  }
  std::printf("network at capacity: %zu place cells, %zu prototypes, %zu contexts (N_L = %zu per place, %zu per "
              "panorama)\n",
              learned->place_cells.size(), learned->landmarks.size(), learned->contexts.size(),
              Full::landmarks_per_place, Full::landmarks_per_panorama);
  std::printf("footprint: Controller<DefaultCapacity> %zu bytes, of which Network %zu bytes\n",
              sizeof(Controller<Full>), sizeof(Network<Full>));

  // A full panorama the network recognises, so place cells, contexts and inhibition all carry real activity.
  const Panorama<Full> panorama = leash::test::synthetic_panorama<Full>(3, recipe, Full::landmarks_per_panorama);
  const PanSweepParameters sweep;
  std::vector<std::unique_ptr<GrayImage>> images;
  for (std::size_t k = 0; k < sweep.angle_count; ++k) {
    images.push_back(leash::test::random_rectangles_image(static_cast<std::uint32_t>(11 + k), 14));
  }

  StepTimes times;
  {
    auto navigator = std::make_unique<Navigator<Full>>();
    navigator->load_network(*learned);
    navigator->step(NavigatorInput{}, &panorama);
    run_whole(*navigator, panorama, iterations, times);
  }
  auto navigator = std::make_unique<Navigator<Full>>();
  navigator->load_network(*learned);
  navigator->step(NavigatorInput{}, &panorama);
  run_spread(*navigator, panorama, images, iterations, times);

  report("control step, full capacity, no image", times.plain_us, 50.0, GoalOn::median);
  // The worst step but 1 in 100 within 2 ms on this machine: an onboard computer 3-5 times slower then still keeps
  // to the 50 ms period.
  report("control step with an image (vision + recognition)", times.image_us, 2000.0, GoalOn::p99);
  report("control step completing a panorama", times.completing_us, 2000.0, GoalOn::p99);
  report("not spread: a whole panorama's update in one step", times.whole_us, 2000.0, GoalOn::p99);
  const double worst_p99_us = std::max(leash::test::percentiles(times.image_us).p99,
                                       leash::test::percentiles(times.completing_us).p99);
  const double whole_p99_us = leash::test::percentiles(times.whole_us).p99;
  std::printf("worst control step p99 %.2f us (goal <= 2000 us, ratio %.3f); the whole update in one step %.2f us "
              "without vision (worst / whole %.3f)\n",
              worst_p99_us, worst_p99_us / 2000.0, whole_p99_us, worst_p99_us / whole_p99_us);
  std::printf("  (place cells grew to %zu, contexts to %zu during the run)\n", navigator->network().place_cells.size(),
              navigator->network().contexts.size());

  // A place cell recruited on a new panorama when the prototype memory is full, as it is on the robot long before
  // the place cells are (a place stores up to N_L new prototypes): each landmark is compared with every prototype.
  // The navigator recruits on the panorama it last recognised, screened by that recognition (not timed here: it
  // is the completing step's); before, every landmark was compared with every prototype.
  {
    std::vector<double> screened_us;
    std::vector<double> plain_us;
    auto network = std::make_unique<Network<Full>>();
    const leash::test::NetworkRecipe novel{.place_cells = 1, .distinct_views = Full::landmarks_per_panorama,
                                           .contexts = 0, .seed = 977};
    const Panorama<Full> unseen = leash::test::synthetic_panorama<Full>(0, novel, Full::landmarks_per_panorama);
    PlaceCells<Full>::Activities raw{};
    for (int run = 0; run < std::max(50, iterations / 100); ++run) {
      int index = kNone;
      *network = *learned;
      network->place_cells.restore(network->place_cells.size() - 1);
      network->place_cells.compute(unseen, network->landmarks, raw);
      screened_us.push_back(
          time_us([&] { network->place_cells.recruit_on_computed(unseen, network->landmarks, index); }));
      *network = *learned;
      network->place_cells.restore(network->place_cells.size() - 1);
      plain_us.push_back(time_us([&] { network->place_cells.recruit(unseen, network->landmarks, index); }));
    }
    report("recruiting a place cell, prototypes full", screened_us, 2000.0, GoalOn::p99);
    report("before: the same comparing every prototype", plain_us, 2000.0, GoalOn::p99);
  }

  // Vision: K = 6 textured images, the whole extraction of one panorama.
  LandmarkExtractor extractor;
  PanoramaBuilder<Full::landmarks_per_panorama> builder;
  BoundedVector<Landmark, kMaxLandmarksPerImage> image_landmarks;
  const float heading_rad = 0.3F;
  std::vector<double> vision_us;
  const int vision_runs = std::max(50, iterations / 100);
  for (int run = 0; run < vision_runs; ++run) {
    vision_us.push_back(time_us([&] {
      builder.begin();
      for (std::size_t k = 0; k < sweep.angle_count; ++k) {
        extractor.extract(*images[k], heading_rad, sweep.azimuths_rad[k] - heading_rad, image_landmarks);
        for (const Landmark& landmark : image_landmarks) builder.add(landmark);
      }
    }));
  }
  report("vision of one 6-image panorama", vision_us, 5000.0, GoalOn::median);
  std::printf("  (%zu landmarks in the panorama)\n", builder.landmarks().size());
  return 0;
}
