// Output files appear whole or not at all: content goes to a temporary file in the same
// folder, which is renamed over the target only once fully written.
#pragma once

#include <string>

namespace hump {

/// Writes `content` to `path` atomically; creates missing parent folders. Throws
/// std::runtime_error naming the path and the system error on failure (no partial file left).
void write_file_atomically(const std::string& path, const std::string& content);

/// The whole file as bytes. Throws std::runtime_error("cannot read PATH") when it cannot be
/// opened.
std::string read_file_bytes(const std::string& path);

}  // namespace hump
