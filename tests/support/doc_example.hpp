// The example of a doc page, so that tests read what the docs show and it cannot go stale.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace hump::test {

/// The first ```yaml block after "## A complete short example" in docs/<page>; empty if none.
inline std::string doc_example(const std::string& page) {
  std::ifstream in(std::string(HUMP_SOURCE_DIR) + "/docs/" + page);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t section = s.find("## A complete short example");
  if (section == std::string::npos) return "";
  const std::size_t begin = s.find("```yaml\n", section);
  if (begin == std::string::npos) return "";
  const std::size_t end = s.find("```", begin + 8);
  if (end == std::string::npos) return "";
  return s.substr(begin + 8, end - begin - 8);
}

}  // namespace hump::test
