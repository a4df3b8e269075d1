#pragma once
// Small numeric helpers shared by the stages' reports and messages.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace zipit::detail {

/// Mean and coefficient of variation (std / mean) of `values`; both 0 when empty.
inline void mean_and_cv(const std::vector<double>& values, double& mean, double& cv) {
  mean = cv = 0;
  if (values.empty()) return;
  double sum = 0, sum2 = 0;
  for (double v : values) sum += v, sum2 += v * v;
  const double k = double(values.size());
  mean = sum / k;
  cv = std::sqrt(std::max(0.0, sum2 / k - mean * mean)) / mean;
}

/// A number in its short form for messages: "-2", "0.5", not "-2.000000".
inline std::string short_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

} // namespace zipit::detail
