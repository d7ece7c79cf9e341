#pragma once
// sim/worlds/fig4.yaml, compiled into the bridge: the vcan VM carries programs but no data files, and fig4's
// pictures are drawn from seeds, so the text is the whole world.

namespace leash::sim::bridge {

/// The YAML text of sim/worlds/fig4.yaml at build time.
extern const char* const kFig4WorldYaml;

}  // namespace leash::sim::bridge
