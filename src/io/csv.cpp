#include "hump/io/csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <string_view>
#include <vector>

#include "hump/io/input_error.hpp"

namespace hump {
namespace {

constexpr std::array<std::string_view, 4> kColumns = {"t", "x", "y", "z"};
constexpr std::string_view kHeader = "t,x,y,z";

struct Field {
  std::string_view text;  // trimmed
  int column = 1;         // 1-based column of the first character (or of the gap if empty)
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Splits a line at commas, trimming blanks around each field.
std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t a = begin, b = end;
    while (a < b && is_blank(line[a])) ++a;
    while (b > a && is_blank(line[b - 1])) --b;
    fields.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

// Quotes a found value for a message, shortened if long.
std::string shown(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out(1, '`');
  out.append(text.substr(0, kMax));
  if (text.size() > kMax) out.append("...");
  out.push_back('`');
  return out;
}

std::string join(const std::vector<Field>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ",";
    out += fields[i].text;
  }
  return out;
}

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  HandPath read(std::istream& in) {
    std::string line;
    int header_line = 0;
    while (std::getline(in, line)) {
      ++line_;
      std::string_view view = line;
      if (line_ == 1 && view.starts_with("\xEF\xBB\xBF")) view.remove_prefix(3);  // UTF-8 BOM
      if (view.ends_with('\r')) view.remove_suffix(1);
      if (skippable(view)) continue;
      if (header_line == 0) {
        check_header(view);
        header_line = line_;
      } else {
        read_row(view);
      }
    }
    if (header_line == 0)
      fail(std::max(line_, 1), 1, "header",
           line_ == 0 ? "the file is empty, expected a header line `t,x,y,z`"
                      : "no header found, expected a header line `t,x,y,z`");
    if (static_cast<Eigen::Index>(t_.size()) < HandPath::kMinSamples)
      fail(line_, 0, "",
           "found " + std::to_string(t_.size()) + " data rows, expected at least " +
               std::to_string(HandPath::kMinSamples) + " (the jerk needs 4 samples)");
    Eigen::VectorXd t =
        Eigen::Map<const Eigen::VectorXd>(t_.data(), static_cast<Eigen::Index>(t_.size()));
    Eigen::Matrix3Xd p =
        Eigen::Map<const Eigen::Matrix3Xd>(p_.data(), 3, static_cast<Eigen::Index>(t_.size()));
    return HandPath(std::move(t), std::move(p));
  }

 private:
  static bool skippable(std::string_view line) {
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    return i == line.size() || line[i] == '#';
  }

  [[noreturn]] void fail(int line, int column, const std::string& field,
                         const std::string& what) const {
    throw InputError(name_, line, column, field, what);
  }

  void check_header(std::string_view line) const {
    const std::vector<Field> fields = split(line);
    const std::size_t common = std::min(fields.size(), kColumns.size());
    for (std::size_t k = 0; k < common; ++k)
      if (fields[k].text != kColumns[k])
        fail(line_, fields[k].column, "header",
             "column " + std::to_string(k + 1) + " is " + shown(fields[k].text) + ", expected `" +
                 std::string(kColumns[k]) + "` (header " + std::string(kHeader) + ")");
    if (fields.size() < kColumns.size()) {
      std::string missing;
      for (std::size_t k = fields.size(); k < kColumns.size(); ++k)
        missing += (missing.empty() ? "`" : ", `") + std::string(kColumns[k]) + "`";
      fail(line_, static_cast<int>(line.size()) + 1, "header",
           "found " + std::to_string(fields.size()) + " columns " + shown(join(fields)) +
               ", expected 4 columns " + std::string(kHeader) + "; missing " + missing);
    }
    if (fields.size() > kColumns.size())
      fail(line_, fields[kColumns.size()].column, "header",
           "unexpected extra column " + shown(fields[kColumns.size()].text) +
               ", expected exactly " + std::string(kHeader));
  }

  void read_row(std::string_view line) {
    const std::vector<Field> fields = split(line);
    if (fields.size() < kColumns.size())
      fail(line_, static_cast<int>(line.size()) + 1, std::string(kColumns[fields.size()]),
           "missing value: found " + std::to_string(fields.size()) +
               " fields, expected 4 fields t,x,y,z");
    if (fields.size() > kColumns.size())
      fail(line_, fields[kColumns.size()].column, "row",
           "unexpected extra field " + shown(fields[kColumns.size()].text) + ": found " +
               std::to_string(fields.size()) + " fields, expected 4 fields t,x,y,z");
    std::array<double, 4> values{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) values[k] = number(fields[k], k);
    if (!t_.empty() && !(values[0] > t_.back()))
      fail(line_, fields[0].column, "t",
           "t = " + std::string(fields[0].text) + " s is not after t = " + previous_t_text_ +
               " s on line " + std::to_string(previous_t_line_) +
               ", expected strictly increasing times");
    t_.push_back(values[0]);
    previous_t_text_ = std::string(fields[0].text);
    previous_t_line_ = line_;
    p_.insert(p_.end(), values.begin() + 1, values.end());
  }

  double number(const Field& field, std::size_t k) const {
    const std::string name(kColumns[k]);
    const char* unit = k == 0 ? "s" : "m";
    std::string_view text = field.text;
    if (text.empty()) fail(line_, field.column, name, "empty value, expected a number");
    if (text.starts_with('+')) text.remove_prefix(1);  // from_chars does not take '+'
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc::result_out_of_range)
      fail(line_, field.column, name,
           shown(field.text) + " is out of range, expected a finite number in " + unit);
    if (error != std::errc{} || end != text.data() + text.size())
      fail(line_, field.column, name,
           shown(field.text) + " is not a number, expected a decimal number in " + unit);
    if (!std::isfinite(value))
      fail(line_, field.column, name,
           shown(field.text) + " is not finite, expected a finite number in " + unit);
    return value;
  }

  std::string name_;
  int line_ = 0;
  std::vector<double> t_;
  std::vector<double> p_;  // x, y, z per sample
  std::string previous_t_text_;
  int previous_t_line_ = 0;
};

}  // namespace

HandPath read_hand_path_csv(const std::filesystem::path& file) {
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored))
    throw InputError(file.string(), 0, 0, "",
                     "is a directory, expected a readable CSV file with header t,x,y,z");
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string(), 0, 0, "",
                     "cannot open the file, expected a readable CSV file with header t,x,y,z");
  return Reader(file.string()).read(in);
}

HandPath read_hand_path_csv(std::istream& in, const std::string& name) {
  return Reader(name).read(in);
}

void write_hand_path_csv(std::ostream& out, const HandPath& path) {
  // Shortest representation that reads back to the same double.
  auto put = [&out](double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.write(buffer.data(), result.ptr - buffer.data());
  };
  out << kHeader << '\n';
  for (Eigen::Index i = 0; i < path.size(); ++i) {
    put(path.t()(i));
    for (Eigen::Index k = 0; k < 3; ++k) {
      out << ',';
      put(path.position()(k, i));
    }
    out << '\n';
  }
}

}  // namespace hump
