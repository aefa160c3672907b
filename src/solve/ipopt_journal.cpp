#include "ipopt_journal.hpp"

#include <cstdio>

namespace hump::detail {

StringJournal::StringJournal(const std::string& name) : Ipopt::Journal(name, Ipopt::J_NONE) {}

void StringJournal::PrintImpl(Ipopt::EJournalCategory /*category*/, Ipopt::EJournalLevel /*level*/,
                              const char* str) {
  text_ += str;
}

void StringJournal::PrintfImpl(Ipopt::EJournalCategory /*category*/, Ipopt::EJournalLevel /*level*/,
                               const char* pformat, va_list ap) {
  // Measure first (on a copy: a va_list can be walked once), then format in place.
  va_list measure;
  va_copy(measure, ap);
  const int length = std::vsnprintf(nullptr, 0, pformat, measure);
  va_end(measure);
  if (length <= 0) return;
  const std::size_t old_size = text_.size();
  text_.resize(old_size + static_cast<std::size_t>(length) + 1);
  std::vsnprintf(text_.data() + old_size, static_cast<std::size_t>(length) + 1, pformat, ap);
  text_.resize(old_size + static_cast<std::size_t>(length));  // drop the terminator
}

std::vector<std::string> flagged_derivative_lines(std::string_view checker_output) {
  constexpr std::string_view kBlanks = " \t\r";
  std::vector<std::string> flagged;
  while (!checker_output.empty()) {
    const std::size_t end = checker_output.find('\n');
    std::string_view line = checker_output.substr(0, end);
    checker_output =
        end == std::string_view::npos ? std::string_view{} : checker_output.substr(end + 1);
    const std::size_t first = line.find_first_not_of(kBlanks);
    if (first == std::string_view::npos || line[first] != '*') continue;
    line.remove_prefix(first + 1);
    const std::size_t begin = line.find_first_not_of(kBlanks);
    const std::size_t last = line.find_last_not_of(kBlanks);
    if (begin == std::string_view::npos) continue;
    flagged.emplace_back(line.substr(begin, last - begin + 1));
  }
  return flagged;
}

}  // namespace hump::detail
