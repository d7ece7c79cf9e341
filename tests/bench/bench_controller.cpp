// Benchmark (prints numbers; asserts nothing about time): the control step at full capacity without vision,
// the place-cell update of one panorama at full capacity, and the vision of one K-image panorama.
// Goals on the development machine (docs/benchmarks.md): step < 50 us, one panorama's vision < 5 ms.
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

}  // namespace

int main(int argc, char** argv) {
  int iterations = 20000;
  CLI::App app{"the controller's step cost at full capacity"};
  app.add_option("--iterations", iterations, "control steps per measurement")->check(CLI::Range(100, 10000000));
  CLI11_PARSE(app, argc, argv);

  using Full = DefaultCapacity;
  auto navigator = std::make_unique<Navigator<Full>>();
  leash::test::NetworkRecipe recipe;
  recipe.place_cells = Full::place_cells;
  recipe.distinct_views = Full::landmark_prototypes;
  recipe.contexts = Full::contexts;
  {
    auto learned = std::make_unique<Network<Full>>();
    if (!leash::test::learn_synthetic(*learned, recipe)) {
      std::fprintf(stderr, "could not fill the network to capacity\n");
      return 1;
    }
    navigator->load_network(*learned);
  }
  const auto& network = navigator->network();
  std::printf("network at capacity: %zu place cells, %zu prototypes, %zu contexts (N_L = %zu per place, %zu per "
              "panorama)\n",
              network.place_cells.size(), network.landmarks.size(), network.contexts.size(), Full::landmarks_per_place,
              Full::landmarks_per_panorama);
  std::printf("footprint: Controller<DefaultCapacity> %zu bytes, of which Network %zu bytes\n",
              sizeof(Controller<Full>), sizeof(Network<Full>));

  // A full panorama the network recognises, so place cells, contexts and inhibition all carry real activity.
  const Panorama<Full> panorama = leash::test::synthetic_panorama<Full>(3, recipe, Full::landmarks_per_panorama);
  NavigatorInput input;
  input.range_m = 1.0F;
  navigator->step(input, &panorama);

  std::vector<double> step_us;
  std::vector<double> panorama_us;
  step_us.reserve(static_cast<std::size_t>(iterations));
  for (int i = 0; i < iterations; ++i) {
    input.time_s = 0.05 * (i + 1);
    // The teacher corrects 2 s out of every 10 s, so detection, contexts, inhibition and vigilance all work.
    const bool teaching = (i % 200) < 40;
    input.teacher = teaching ? TeacherTurn{true, 0.8F} : TeacherTurn{};
    input.heading_rad = wrap_to_two_pi(input.heading_rad + (teaching ? 0.04F : -0.01F));
    input.gripper = static_cast<GripperWidthClass>((i / 500) % 3);
    if (i % 20 == 19) {
      panorama_us.push_back(time_us([&] { navigator->step(input, &panorama); }));
    } else {
      step_us.push_back(time_us([&] { navigator->step(input, nullptr); }));
    }
  }
  report("control step, full capacity, no panorama", step_us, 50.0, GoalOn::median);
  // The worst step but 1 in 100 within 2 ms on this machine: an onboard computer 3-5 times slower then still keeps
  // to the 50 ms period.
  report("control step with a place-cell update", panorama_us, 2000.0, GoalOn::p99);
  std::printf("  (place cells grew to %zu, contexts to %zu during the run)\n", network.place_cells.size(),
              network.contexts.size());

  // Vision: K = 6 textured images, the whole extraction of one panorama.
  LandmarkExtractor extractor;
  PanoramaBuilder<Full::landmarks_per_panorama> builder;
  BoundedVector<Landmark, kMaxLandmarksPerImage> image_landmarks;
  std::vector<std::unique_ptr<GrayImage>> images;
  const PanSweepParameters sweep;
  const float heading_rad = 0.3F;
  for (std::size_t k = 0; k < sweep.angle_count; ++k) {
    images.push_back(leash::test::random_rectangles_image(static_cast<std::uint32_t>(11 + k), 14));
  }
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
