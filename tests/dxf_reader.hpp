#pragma once
// A small DXF reader for the tests: the (group code, value) pairs of a file and the entities of
// its ENTITIES section, each POLYLINE with its VERTEX list (checked to end with SEQEND).
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Core>

namespace zipit::test::dxf {


using Groups = std::vector<std::pair<int, std::string>>;

inline Groups read_groups(const std::string& dxf) {
  std::istringstream in(dxf);
  Groups groups;
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) groups.emplace_back(std::stoi(code), value);
  return groups;
}

struct Entity {
  std::string type;
  std::multimap<int, std::string> tags;
  std::vector<Eigen::Vector2d> vertices; // a POLYLINE's VERTEX list
  std::string value(int code) const {
    auto it = tags.find(code);
    return it == tags.end() ? "" : it->second;
  }
  double number(int code) const { return std::stod(value(code)); }
};

inline std::vector<Entity> read_entities(const Groups& g) {
  std::vector<Entity> out;
  std::size_t i = 0;
  while (i + 1 < g.size() && !(g[i].first == 2 && g[i].second == "ENTITIES")) ++i;
  REQUIRE(i + 1 < g.size());
  ++i;
  Entity* polyline = nullptr;
  while (i < g.size() && !(g[i].first == 0 && g[i].second == "ENDSEC")) {
    REQUIRE(g[i].first == 0);
    Entity e;
    e.type = g[i].second;
    for (++i; i < g.size() && g[i].first != 0; ++i) e.tags.emplace(g[i].first, g[i].second);
    if (e.type == "VERTEX") {
      REQUIRE(polyline != nullptr);
      REQUIRE(e.value(8) == polyline->value(8));
      polyline->vertices.emplace_back(e.number(10), e.number(20));
    } else if (e.type == "SEQEND") {
      REQUIRE(polyline != nullptr);
      polyline = nullptr;
    } else {
      REQUIRE(polyline == nullptr); // every POLYLINE ends with SEQEND before the next entity
      out.push_back(e);
      if (e.type == "POLYLINE") polyline = &out.back();
    }
  }
  REQUIRE(polyline == nullptr);
  return out;
}

} // namespace zipit::test::dxf
