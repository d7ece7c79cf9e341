// The firmware depends on Eigen and a short list of freestanding-friendly standard headers, nothing else: no
// OpenCV, Bullet, DDS, POSIX, threads, clocks or I/O (docs/design.md, layout and dependency rules). A whitelist rather
// than a blacklist, so a new kind of dependency fails here until someone decides it belongs.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

const std::set<std::string> kAllowedSystemHeaders = {
    "algorithm", "array", "bit", "cmath", "concepts", "cstddef", "cstdint", "cstring", "limits", "numbers",
    "numeric", "optional", "span", "type_traits", "utility", "Eigen/Core", "Eigen/Dense",
};

struct Include {
  std::string file;
  int line = 0;
  std::string header;
  bool quoted = false;
};

std::vector<Include> includes_under(const std::filesystem::path& root) {
  const std::regex include_line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> found;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".hpp" && extension != ".cpp" && extension != ".h") continue;
    std::ifstream source(entry.path());
    std::string text;
    int line = 0;
    while (std::getline(source, text)) {
      ++line;
      std::smatch match;
      if (std::regex_search(text, match, include_line)) {
        found.push_back({entry.path().string(), line, match[2].str(), match[1].str() == "\""});
      }
    }
  }
  return found;
}

bool allowed(const Include& include) {
  if (include.quoted) return include.header.rfind("firmware/", 0) == 0;
  return kAllowedSystemHeaders.count(include.header) == 1;
}

}  // namespace

TEST_CASE("firmware/ includes only firmware/, Eigen and whitelisted standard headers") {
  const std::vector<Include> includes = includes_under(LEASH_FIRMWARE_DIR);
  REQUIRE(includes.size() > 50);  // the scan did find the firmware
  for (const Include& include : includes) {
    INFO(include.file << ":" << include.line << " includes " << include.header);
    CHECK(allowed(include));
  }
}

TEST_CASE("the dependency rule rejects what it must") {
  CHECK_FALSE(allowed({"x.cpp", 1, "opencv2/core.hpp", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "btBulletDynamicsCommon.h", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "dds/dds.h", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "unistd.h", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "sys/socket.h", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "thread", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "chrono", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "iostream", false}));
  CHECK_FALSE(allowed({"x.cpp", 1, "hal/compass.hpp", true}));
  CHECK(allowed({"x.cpp", 1, "firmware/model/contexts.hpp", true}));
}
