#pragma once
// Counts in the summaries: "1 sheet", "3 sheets", "1 vertex", "2 vertices".
#include <cstddef>
#include <string>

namespace zipit::cli {

/// `n` and the noun, singular for exactly one; `plural_form` when the plural is not noun + "s".
inline std::string count_of(long long n, const std::string& noun, const std::string& plural_form = "") {
  const std::string plural = plural_form.empty() ? noun + "s" : plural_form;
  return std::to_string(n) + " " + (n == 1 ? noun : plural);
}

inline std::string count_of(std::size_t n, const std::string& noun, const std::string& plural_form = "") {
  return count_of(static_cast<long long>(n), noun, plural_form);
}

inline std::string count_of(int n, const std::string& noun, const std::string& plural_form = "") {
  return count_of(static_cast<long long>(n), noun, plural_form);
}

} // namespace zipit::cli
