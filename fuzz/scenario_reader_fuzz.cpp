// libFuzzer target: the scenario, robot and scene readers on arbitrary bytes. Their contract
// (docs/hostile-input.md): any input either reads or throws hump::InputError; anything else
// that escapes (another exception, a crash, a sanitizer report, a hang) is a bug. Built and
// run by scripts/fuzz; relative file names inside an input resolve against the source folder,
// so that `robot: {file: robots/aros.yaml}` in a seed reads ARoS.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hump/io/input_error.hpp"
#include "hump/io/robot_file.hpp"
#include "hump/io/scenario_file.hpp"
#include "hump/io/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    hump::read_scenario_string(text, "fuzz.yaml", HUMP_SOURCE_DIR);
  } catch (const hump::InputError&) {
  }
  try {
    hump::read_robot_string(text, "fuzz.yaml", "right");
  } catch (const hump::InputError&) {
  }
  try {
    hump::read_scene_string(text, "fuzz.yaml");
  } catch (const hump::InputError&) {
  }
  return 0;
}
