// Hand paths as CSV: a header line `t,x,y,z`, then one sample per line (t in s, x y z in m).
// Blank lines and lines starting with '#' are skipped; fields may be padded with spaces.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "hump/metrics/hand_path.hpp"

namespace hump {

/// Reads a hand path from a CSV file. Throws hump::InputError (file, 1-based line and column)
/// when the file is missing or empty, the header is not exactly t,x,y,z, a row has too few or
/// too many fields, a value is not a finite number, t does not strictly increase, or there
/// are fewer than HandPath::kMinSamples rows.
HandPath read_hand_path_csv(const std::filesystem::path& file);

/// The same from a stream; `name` is the file name used in error messages.
HandPath read_hand_path_csv(std::istream& in, const std::string& name);

/// Writes `path` in the format read_hand_path_csv() reads, with round-trip precision.
void write_hand_path_csv(std::ostream& out, const HandPath& path);

}  // namespace hump
