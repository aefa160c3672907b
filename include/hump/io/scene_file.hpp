// Reading scene files (YAML; format in docs/scene-file.md): the objects on the table with
// their poses and primitive shapes, and named target poses. Every problem is an InputError
// with file, line, column and field path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hump/scene/scene.hpp"

namespace hump {

class YamlNode;  // hump/io/yaml_reader.hpp

/// The top-level keys read_scene_section() reads; a document reader that embeds a scene (the
/// scenario file) allows them beside its own.
inline const std::vector<std::string_view> kSceneSectionKeys = {"objects", "targets"};

/// Reads a scene file: a map with `objects:` and `targets:` (and `units:`) only.
/// Lengths in m and angles in rad in the result.
Scene read_scene_file(const std::string& path);

/// The same from text; `display_name` stands for the file name in messages.
Scene read_scene_string(const std::string& text, const std::string& display_name);

/// Reads the scene section of a document: the `objects:` and `targets:` fields of `root`
/// (a map), both optional. Does not check root's other keys; that is the caller's job.
Scene read_scene_section(const YamlNode& root);

}  // namespace hump
