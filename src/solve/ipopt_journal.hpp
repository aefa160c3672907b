// Internal: capturing what IPOPT's derivative checker prints. The checker writes only to
// IPOPT's journalist (category J_NLP, level J_WARNING for entries, marked '*' when flagged),
// so we register a journal that keeps that category in memory and parse it afterwards.
#pragma once

#include <IpJournalist.hpp>
#include <cstdarg>
#include <string>
#include <string_view>
#include <vector>

namespace hump::detail {

/// An Ipopt::Journal that appends the accepted output to a string.
class StringJournal final : public Ipopt::Journal {
 public:
  /// Accepts nothing until SetPrintLevel() opens a category.
  explicit StringJournal(const std::string& name);
  const std::string& text() const { return text_; }

 protected:
  void PrintImpl(Ipopt::EJournalCategory category, Ipopt::EJournalLevel level,
                 const char* str) override;
  void PrintfImpl(Ipopt::EJournalCategory category, Ipopt::EJournalLevel level, const char* pformat,
                  va_list ap) override;
  void FlushBufferImpl() override {}

 private:
  std::string text_;
};

/// The derivative checker's flagged entries: every line whose first non-blank character is
/// '*', without the '*' and surrounding blanks, e.g.
/// "grad_f[          1] = 1.2e+00    ~ 2.2e+00  [4.5e-01]" or "jac_g [    0,    3] = ...".
std::vector<std::string> flagged_derivative_lines(std::string_view checker_output);

}  // namespace hump::detail
