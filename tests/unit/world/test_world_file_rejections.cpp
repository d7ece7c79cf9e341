// Every way a world file can be wrong gives an error naming the right line and field, and nothing throws.

#include <catch2/catch.hpp>

#include <optional>
#include <vector>

#include "host/memory_file/read_file.hpp"
#include "sim/world/world_file.hpp"
#include "tests/unit/memory/temporary_directory.hpp"
#include "tests/unit/world/world_test_support.hpp"

using namespace leash::sim;
using Catch::Matchers::Contains;
using leash::test::kSmallRoomHead;

namespace {

/// A valid block line for line 5 (after "blocks:" on line 4).
const std::string kBlockP = "  - {name: P, colour: [255, 255, 255], x_m: 1, y_m: 1, height_m: 0.25}\n";

struct Rejection {
  const char* what;
  std::string yaml;
  int line;
  std::string field;
  std::string message_part;
};

void check_rejections(const std::vector<Rejection>& cases, const std::string& base_directory = "") {
  for (const Rejection& rejection : cases) {
    INFO(rejection.what << "\n" << rejection.yaml);
    const WorldLoad load = parse_world(rejection.yaml, "case.yaml", base_directory);
    INFO(load.describe());
    REQUIRE_FALSE(load.ok());
    CHECK(load.error().file == "case.yaml");
    CHECK(load.error().line == rejection.line);
    CHECK(load.error().field == rejection.field);
    CHECK_THAT(load.error().message, Contains(rejection.message_part));
  }
}

}  // namespace

TEST_CASE("a missing required key is named at its mapping's line") {
  check_rejections({
      {"no robot start", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n", 1, "robot_start",
       "missing required key"},
      {"no version", "room: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n", 1, "version", "missing required key"},
      {"no depth", "version: 1\nroom:\n  width_m: 6\n  wall_height_m: 1.5\nrobot_start: {x_m: 1, y_m: 1, heading_deg: 0}\n",
       2, "room.depth_m", "missing required key"},
      {"no heading", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\nrobot_start: {x_m: 1, y_m: 1}\n",
       3, "robot_start.heading_deg", "missing required key"},
      {"block without height", kSmallRoomHead + "blocks:\n  - {name: P, colour: [255, 255, 255], x_m: 1, y_m: 1}\n", 5,
       "blocks[0].height_m", "missing required key"},
      {"picture without seed or file", kSmallRoomHead + "pictures:\n  - {wall: north, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 0.5}\n",
       5, "pictures[0]", "needs a seed or an image_file"},
  });
}

TEST_CASE("unknown and repeated keys are rejected, so a typo cannot pass silently") {
  check_rejections({
      {"typo in room", "version: 1\nroom:\n  width_m: 6\n  depht_m: 5\n  wall_height_m: 1.5\n", 4, "room.depht_m",
       "unknown key; expected one of: width_m, depth_m"},
      {"unknown top-level key", kSmallRoomHead + "lights: on\n", 4, "lights", "unknown key"},
      {"heading in radians by name", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n"
                                     "robot_start: {x_m: 3, y_m: 2.5, heading_rad: 1.57}\n",
       3, "robot_start.heading_rad", "unknown key"},
      {"typo in a block", kSmallRoomHead + "blocks:\n" + kBlockP + "  - name: Q\n    colour: [1, 2, 3]\n    x_m: 4\n    y_m: 4\n"
                          "    hieght_m: 0.25\n",
       10, "blocks[1].hieght_m", "unknown key"},
      {"key given twice", "version: 1\nroom:\n  width_m: 6\n  depth_m: 5\n  width_m: 7\n  wall_height_m: 1.5\n", 5,
       "room.width_m", "duplicate key (first given on line 3)"},
      {"seed and file", kSmallRoomHead + "pictures:\n  - {wall: north, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 0.5, seed: 3,"
                        " image_file: a.pgm}\n",
       5, "pictures[0].image_file", "not both"},
  });
}

TEST_CASE("values of the wrong type are rejected") {
  check_rejections({
      {"text for a length", "version: 1\nroom: {width_m: six, depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "expected a number, found 'six'"},
      {"quoted number", "version: 1\nroom: {width_m: '6', depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "expected a number, found the quoted string '6'"},
      {"empty value", "version: 1\nroom:\n  width_m:\n  depth_m: 5\n", 3, "room.width_m", "found an empty value"},
      {"list for a length", "version: 1\nroom: {width_m: [6], depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "found a list"},
      {"fraction for a gray", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5, wall_gray: 12.5}\n", 2,
       "room.wall_gray", "expected an integer in 0..255"},
      {"room not a mapping", "version: 1\nroom: 6\n", 2, "room", "expected a mapping"},
      {"blocks not a list", kSmallRoomHead + "blocks: {name: P}\n", 4, "blocks", "expected a list"},
      {"colour by name", kSmallRoomHead + "blocks:\n  - {name: P, colour: white, x_m: 1, y_m: 1, height_m: 0.25}\n", 5,
       "blocks[0].colour", "expected [r, g, b] with 0..255 values"},
      {"colour with two channels", kSmallRoomHead + "blocks:\n  - {name: P, colour: [1, 2], x_m: 1, y_m: 1, height_m: 0.25}\n",
       5, "blocks[0].colour", "expected [r, g, b] with 0..255 values"},
      {"negative seed", kSmallRoomHead + "pictures:\n  - {wall: north, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 0.5, seed: -3}\n",
       5, "pictures[0].seed", "expected an integer"},
      {"unknown wall", kSmallRoomHead + "pictures:\n  - {wall: up, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 0.5, seed: 3}\n",
       5, "pictures[0].wall", "expected south, east, north or west, found 'up'"},
      {"wrong version", "version: 2\n", 1, "version", "reads world format version 1"},
  });
}

TEST_CASE("out-of-range and non-finite values are rejected") {
  check_rejections({
      {"zero room", "version: 1\nroom: {width_m: 0, depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "must be > 0 and <= 100 m, found 0"},
      {"huge room", "version: 1\nroom:\n  width_m: 6\n  depth_m: 500\n", 4, "room.depth_m", "<= 100 m, found 500"},
      {"negative wall height", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: -1.5}\n", 2,
       "room.wall_height_m", "must be > 0"},
      {"gray above 255", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5, floor_gray: 256}\n", 2,
       "room.floor_gray", "256 is outside 0..255"},
      {"colour above 255", kSmallRoomHead + "blocks:\n  - {name: P, colour: [255, 256, 0], x_m: 1, y_m: 1, height_m: 0.25}\n", 5,
       "blocks[0].colour", "expected [r, g, b] with 0..255 values"},
      {"not a number", "version: 1\nroom: {width_m: .nan, depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "must be a finite number"},
      {"infinite", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\nrobot_start: {x_m: 1, y_m: -.inf, heading_deg: 0}\n",
       3, "robot_start.y_m", "must be a finite number"},
      {"overflowing", "version: 1\nroom: {width_m: 1e999, depth_m: 5, wall_height_m: 1.5}\n", 2, "room.width_m",
       "out of range"},
      {"start outside the room", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n"
                                 "robot_start:\n  x_m: 3\n  y_m: 5.5\n  heading_deg: 0\n",
       5, "robot_start.y_m", "must be within 0.2..4.8 m"},
      {"start against a wall", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n"
                               "robot_start: {x_m: 0.1, y_m: 2, heading_deg: 0}\n",
       3, "robot_start.x_m", "the robot's 0.2 m clearance"},
      {"heading beyond a turn", "version: 1\nroom: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n"
                                "robot_start: {x_m: 1, y_m: 2, heading_deg: 400}\n",
       3, "robot_start.heading_deg", "within -360..360 degrees"},
  });
}

TEST_CASE("a picture must lie on its wall, below the wall's top, apart from the others") {
  const std::string pictures = kSmallRoomHead + "pictures:\n";
  check_rejections({
      {"past the end of the north wall (6 m)",
       pictures + "  - {wall: north, along_m: 5.5, width_m: 1, bottom_m: 0.2, height_m: 0.5, seed: 1}\n", 5,
       "pictures[0].along_m", "spans 5.5..6.5 m, past the north wall's length (6 m)"},
      {"past the end of the east wall (5 m)",
       pictures + "  - wall: east\n    along_m: 4.5\n    width_m: 1\n    bottom_m: 0.2\n    height_m: 0.5\n    seed: 1\n",
       6, "pictures[0].along_m", "past the east wall's length (5 m)"},
      {"wider than its wall", pictures + "  - {wall: west, along_m: 0, width_m: 5.5, bottom_m: 0.2, height_m: 0.5, seed: 1}\n",
       5, "pictures[0].width_m", "is larger than the west wall's length (5 m)"},
      {"above the wall", pictures + "  - {wall: south, along_m: 1, width_m: 1, bottom_m: 1.0, height_m: 0.75, seed: 1}\n", 5,
       "pictures[0].bottom_m", "spans 1..1.75 m, past the wall height (1.5 m)"},
      {"taller than the wall", pictures + "  - {wall: south, along_m: 1, width_m: 1, bottom_m: 0, height_m: 2, seed: 1}\n",
       5, "pictures[0].height_m", "is larger than the wall height"},
      {"negative position", pictures + "  - {wall: south, along_m: -0.1, width_m: 1, bottom_m: 0, height_m: 1, seed: 1}\n",
       5, "pictures[0].along_m", "must be >= 0"},
      {"overlapping another", pictures + "  - {wall: south, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 1, seed: 1}\n"
                                         "  - {wall: south, along_m: 1.5, width_m: 1, bottom_m: 0.5, height_m: 0.5, seed: 2}\n",
       6, "pictures[1]", "overlaps pictures[0] on the south wall"},
  });
}

TEST_CASE("a picture file must exist and be a binary PGM") {
  const leash::test::TemporaryDirectory folder;
  leash::test::write_file(folder / "ascii.pgm", "P2 2 1 255\n16 240\n");
  const std::string picture = kSmallRoomHead + "pictures:\n  - {wall: north, along_m: 1, width_m: 1, bottom_m: 0.2, height_m: 0.5,"
                                      " image_file: ";
  check_rejections(
      {
          {"missing file", picture + "missing.pgm}\n", 5, "pictures[0].image_file", "missing.pgm: cannot read"},
          {"ASCII PGM", picture + "ascii.pgm}\n", 5, "pictures[0].image_file", "only binary PGM (P5)"},
      },
      folder.path().string());
}

TEST_CASE("blocks must stand inside the room, apart from each other and from the robot's start") {
  const std::string blocks = kSmallRoomHead + "blocks:\n";
  check_rejections({
      {"through the east wall", blocks + kBlockP + "  - {name: Q, colour: [1, 2, 3], x_m: 5.9, y_m: 1, height_m: 0.25}\n", 6,
       "blocks[1].x_m", "spans x = 5.75..6.05 m, outside the room (0..6 m)"},
      {"through the south wall", blocks + "  - name: Q\n    colour: [1, 2, 3]\n    x_m: 2\n    y_m: 0.1\n    height_m: 0.25\n",
       8, "blocks[0].y_m", "outside the room (0..5 m)"},
      {"turned into the west wall", blocks + "  - {name: Q, colour: [1, 2, 3], x_m: 0.2, y_m: 1, height_m: 0.25, yaw_deg: 45}\n",
       5, "blocks[0].x_m", "outside the room"},
      {"overlapping another", blocks + kBlockP + "  - {name: Q, colour: [1, 2, 3], x_m: 1.2, y_m: 1.1, height_m: 0.25}\n", 6,
       "blocks[1]", "overlaps blocks[0] (\"P\")"},
      {"turned into another", blocks + kBlockP + "  - {name: Q, colour: [1, 2, 3], x_m: 1.33, y_m: 1, height_m: 0.25, yaw_deg: 45}\n",
       6, "blocks[1]", "overlaps blocks[0]"},
      {"on the robot's start", blocks + "  - {name: Q, colour: [1, 2, 3], x_m: 3.2, y_m: 2.5, height_m: 0.25}\n", 5,
       "blocks[0]", "within 0.2 m of the robot's start (3, 2.5)"},
      {"same name twice", blocks + kBlockP + "  - {name: P, colour: [1, 2, 3], x_m: 4, y_m: 4, height_m: 0.25}\n", 6,
       "blocks[1].name", "duplicate block name (also blocks[0])"},
      {"taller than the walls", blocks + "  - {name: Q, colour: [1, 2, 3], x_m: 1, y_m: 1, height_m: 2}\n", 5,
       "blocks[0].height_m", "<= 1.5 m"},
  });
}

TEST_CASE("a teaching route must join two blocks of the world through free floor, once per direction") {
  const std::string world = kSmallRoomHead + "blocks:\n" + kBlockP +
                            "  - {name: A, colour: [1, 2, 3], x_m: 5, y_m: 4, height_m: 0.25}\nroutes:\n";
  const std::string good = "  - {from: P, to: A, via: [{x_m: 3, y_m: 4}]}\n";
  const WorldLoad load = parse_world(world + good, "case.yaml", "");
  INFO(load.describe());
  REQUIRE(load.ok());
  REQUIRE(load.world().route("P", "A") != nullptr);
  CHECK(load.world().route("P", "A")->via.size() == 1);
  check_rejections({
      {"an unknown block", world + "  - {from: P, to: Z, via: []}\n", 8, "routes[0].to", "names no block (\"Z\")"},
      {"back to itself", world + "  - {from: A, to: A, via: []}\n", 8, "routes[0].to", "another block"},
      {"twice", world + good + good, 9, "routes[1]", "a second route from P to A"},
      {"a via point on a block", world + "  - {from: P, to: A, via: [{x_m: 1.1, y_m: 1.2}]}\n", 8, "routes[0].via[0]",
       "lies within 0.2 m of block \"P\""},
      {"a via point in the wall", world + "  - {from: P, to: A, via: [{x_m: 3, y_m: 4.9}]}\n", 8,
       "routes[0].via[0].y_m", "must be within 0.2..4.8 m"},
      {"no via list", world + "  - {from: P, to: A}\n", 8, "routes[0].via", "missing required key"},
  });
}

TEST_CASE("broken YAML gives an error with a line, not a crash") {
  const leash::FileBytes file = leash::read_file(std::string(LEASH_WORLDS_DIR) + "/fig4.yaml", 1U << 20U);
  REQUIRE(file.status.ok());
  const std::string fig4 = leash::as_text(file);
  // Cut inside a flow mapping on a picture line: an unterminated "{".
  const std::size_t cut = fig4.find("seed: 202");
  REQUIRE(cut != std::string::npos);
  const std::vector<std::string> texts = {
      fig4.substr(0, cut),
      "version: 1\nroom: {width_m: 6, depth_m: 5\nrobot_start: {x_m: 1}\n",
      "version: 1\nroom:\n  width_m: 6\n    depth_m: 5\n",
      "version: 1\nblocks: [[[\n",
      "version: 1\nroom: \"unterminated\n",
      "# a stray comma, which sends yaml-cpp 0.7's LoadAll into an endless loop\n, version: 1\n",
  };
  for (const std::string& text : texts) {
    INFO(text);
    const WorldLoad load = parse_world(text, "broken.yaml", "");
    INFO(load.describe());
    REQUIRE_FALSE(load.ok());
    CHECK(load.error().line > 0);
    CHECK_FALSE(load.error().message.empty());
  }
  // A cut that leaves valid YAML still gives a located error: here the missing robot start.
  const WorldLoad head_only = parse_world(fig4.substr(0, fig4.find("robot_start")), "cut.yaml", "");
  REQUIRE_FALSE(head_only.ok());
  CHECK(head_only.error().field == "robot_start");
  CHECK(head_only.error().line > 0);
}

TEST_CASE("an empty file and a file of several documents are rejected") {
  const WorldLoad empty = parse_world("# nothing here\n", "empty.yaml", "");
  REQUIRE_FALSE(empty.ok());
  CHECK_THAT(empty.error().message, Contains("no YAML document"));
  const WorldLoad two = parse_world(kSmallRoomHead + "---\n" + kSmallRoomHead, "two.yaml", "");
  REQUIRE_FALSE(two.ok());
  CHECK_THAT(two.error().message, Contains("expected one YAML document, found a second one here"));
  CHECK(two.error().line == 4);
}

TEST_CASE("an occasional obstacle's presence must be a share of rounds, named at its line") {
  const std::string obstacle = "  - {name: O, colour: [90, 90, 90], x_m: 2, y_m: 2, height_m: 0.25, presence: ";
  check_rejections({
      {"presence above 1", kSmallRoomHead + "blocks:\n" + kBlockP + obstacle + "1.5}\n", 6, "blocks[1].presence",
       "must be within 0..1, found 1.5"},
      {"negative presence", kSmallRoomHead + "blocks:\n" + kBlockP + obstacle + "-0.5}\n", 6, "blocks[1].presence",
       "must be within 0..1"},
      {"presence not a number", kSmallRoomHead + "blocks:\n" + kBlockP + obstacle + "half}\n", 6,
       "blocks[1].presence", "expected a number, found 'half'"},
  });
}
