#include <catch2/catch.hpp>

#include <vector>

#include "firmware/vision/panorama.hpp"

namespace leash {
namespace {

Landmark landmark_with(float saliency, float azimuth_rad) {
  Landmark landmark;
  landmark.saliency = saliency;
  landmark.azimuth_rad = azimuth_rad;
  landmark.view.values.fill(saliency);
  return landmark;
}

template <std::size_t N>
std::vector<float> saliencies_of(const PanoramaBuilder<N>& builder) {
  std::vector<float> values;
  for (const Landmark& landmark : builder.landmarks()) values.push_back(landmark.saliency);
  return values;
}

TEST_CASE("PanoramaBuilder keeps the N most salient landmarks strongest first") {
  PanoramaBuilder<4> builder;
  builder.begin();
  CHECK(builder.add(landmark_with(0.3F, 0.0F)) != kNone);
  CHECK(builder.add(landmark_with(0.1F, 1.0F)) != kNone);
  CHECK(builder.add(landmark_with(0.5F, 2.0F)) != kNone);
  CHECK(builder.add(landmark_with(0.2F, 3.0F)) != kNone);
  CHECK(saliencies_of(builder) == std::vector<float>{0.5F, 0.3F, 0.2F, 0.1F});

  CHECK(builder.add(landmark_with(0.4F, 4.0F)) != kNone);    // replaces 0.1
  CHECK(builder.add(landmark_with(0.05F, 5.0F)) == kNone);
  CHECK(builder.add(landmark_with(0.2F, 6.0F)) == kNone);  // equal to the weakest: not stronger
  CHECK(builder.add(landmark_with(0.6F, 7.0F)) != kNone);    // replaces 0.2
  CHECK(saliencies_of(builder) == std::vector<float>{0.6F, 0.5F, 0.4F, 0.3F});

  // Each landmark keeps its own azimuth and view through the reordering.
  const auto& kept = builder.landmarks();
  CHECK(kept[0].azimuth_rad == 7.0F);
  CHECK(kept[1].azimuth_rad == 2.0F);
  CHECK(kept[2].azimuth_rad == 4.0F);
  CHECK(kept[3].azimuth_rad == 0.0F);
  CHECK(kept[2].view.values[100] == 0.4F);
}

TEST_CASE("PanoramaBuilder::begin starts an empty panorama") {
  PanoramaBuilder<4> builder;
  builder.begin();
  for (int i = 0; i < 6; ++i) builder.add(landmark_with(0.1F * static_cast<float>(i + 1), 0.0F));
  CHECK(builder.landmarks().size() == 4);
  builder.begin();
  CHECK(builder.landmarks().empty());
  CHECK(builder.add(landmark_with(0.01F, 0.0F)) != kNone);
  CHECK(saliencies_of(builder) == std::vector<float>{0.01F});
}

TEST_CASE("PanoramaBuilder ranks equal saliencies by arrival and keeps the first of equals when full") {
  PanoramaBuilder<1> builder;
  builder.begin();
  builder.add(landmark_with(0.2F, 1.0F));
  builder.add(landmark_with(0.7F, 2.0F));
  builder.add(landmark_with(0.7F, 3.0F));
  builder.add(landmark_with(0.3F, 4.0F));
  REQUIRE(builder.landmarks().size() == 1);
  CHECK(builder.landmarks()[0].saliency == 0.7F);
  CHECK(builder.landmarks()[0].azimuth_rad == 2.0F);

  // With room to spare, equals stay in arrival order.
  PanoramaBuilder<4> roomy;
  roomy.begin();
  roomy.add(landmark_with(0.5F, 1.0F));
  roomy.add(landmark_with(0.5F, 2.0F));
  roomy.add(landmark_with(0.5F, 3.0F));
  CHECK(roomy.landmarks()[0].azimuth_rad == 1.0F);
  CHECK(roomy.landmarks()[1].azimuth_rad == 2.0F);
  CHECK(roomy.landmarks()[2].azimuth_rad == 3.0F);
}

TEST_CASE("PanoramaBuilder gives each kept landmark a slot that follows it as its rank moves") {
  PanoramaBuilder<3> builder;
  builder.begin();
  CHECK(builder.add(landmark_with(0.3F, 0.0F)) == 0);
  CHECK(builder.add(landmark_with(0.1F, 1.0F)) == 1);
  CHECK(builder.add(landmark_with(0.5F, 2.0F)) == 2);
  // Ranks 0.5, 0.3, 0.1 hold the slots they were given on arrival.
  CHECK(builder.slots()[0] == 2);
  CHECK(builder.slots()[1] == 0);
  CHECK(builder.slots()[2] == 1);

  // Full: 0.4 pushes out 0.1 and takes its slot; 0.05 is refused and no slot changes.
  CHECK(builder.add(landmark_with(0.4F, 3.0F)) == 1);
  CHECK(builder.add(landmark_with(0.05F, 4.0F)) == kNone);
  CHECK(saliencies_of(builder) == std::vector<float>{0.5F, 0.4F, 0.3F});
  CHECK(builder.slots()[0] == 2);
  CHECK(builder.slots()[1] == 1);
  CHECK(builder.slots()[2] == 0);

  // A new sweep hands out the slots from the first again.
  builder.begin();
  CHECK(builder.add(landmark_with(0.2F, 0.0F)) == 0);
}

}  // namespace
}  // namespace leash
