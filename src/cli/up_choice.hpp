#pragma once
// `--up`: an axis the user gives, or (auto, the default) the one detect_up_axis() picks.
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "options.hpp"
#include "zipit/mesh/up_axis.hpp"

namespace zipit::cli {

struct UpChoice {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  std::string axis = "z";  ///< as --up writes it
  bool detected = false;   ///< picked by the rule, not given
  double support = 0;      ///< the chosen footprint's support (detected only)
};

/// Checks a given --up without the mesh (so a typo fails before the work).
inline void check_up(const std::string& flag) {
  if (flag != "auto") parse_up(flag);
}

inline UpChoice choose_up(const std::string& flag, const Mesh& mesh) {
  UpChoice c;
  if (flag != "auto") {
    c.up = parse_up(flag);
    c.axis = flag;
    return c;
  }
  const UpAxisChoice detected = detect_up_axis(mesh);
  c.up = detected.chosen.up;
  c.axis = detected.chosen.name;
  c.detected = true;
  c.support = detected.chosen.support;
  return c;
}

/// report.json's input.up: {"axis": "y", "detected": true, "support": 0.36}.
inline nlohmann::json up_report(const UpChoice& c) {
  nlohmann::json j{{"axis", c.axis}, {"detected", c.detected}};
  if (c.detected) j["support"] = c.support;
  return j;
}

} // namespace zipit::cli
