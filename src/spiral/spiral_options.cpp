// What the user chooses about the curve: the options' checks, the default traversal order and
// the windings that give a ribbon width.
#include "zipit/spiral/spiral.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>

#include "zipit/mesh/detail/stats.hpp"
#include "zipit/mesh/error.hpp"

namespace zipit {

namespace {

using detail::short_number;

std::string graph_text(const std::vector<std::vector<int>>& adjacency) {
  std::ostringstream s;
  for (std::size_t i = 0; i < adjacency.size(); ++i) {
    s << (i ? "; " : "") << i << ":";
    for (int j : adjacency[i]) s << " " << j;
  }
  return s.str();
}

bool adjacent(const std::vector<std::vector<int>>& adjacency, int a, int b) {
  const auto& n = adjacency[std::size_t(a)];
  return std::binary_search(n.begin(), n.end(), b);
}

void check_windings(const std::vector<double>& windings, double width, std::size_t n) {
  if (!windings.empty() && windings.size() != n) {
    throw OptionError("spiral.windings", "gives " + std::to_string(windings.size()) + " values, but there are " +
                                             std::to_string(n) + " cylinders");
  }
  for (std::size_t i = 0; i < windings.size(); ++i) {
    if (!std::isfinite(windings[i]) || windings[i] < 0 || (windings[i] == 0 && !(width > 0))) {
      throw OptionError("spiral.windings", "the windings of cylinder " + std::to_string(i) +
                                               " must be positive (got " + short_number(windings[i]) + ")");
    }
  }
}

void check_order(const std::vector<int>& order, const std::vector<std::vector<int>>& adjacency) {
  const std::size_t n = adjacency.size();
  if (order.empty()) return;
  if (order.size() != n) {
    throw OptionError("spiral.order", "names " + std::to_string(order.size()) + " cylinders, but there are " +
                                          std::to_string(n));
  }
  std::vector<char> seen(n, 0);
  for (int c : order) {
    if (c < 0 || std::size_t(c) >= n) {
      throw OptionError("spiral.order", "names cylinder " + std::to_string(c) +
                                            ", which does not exist (cylinders are 0.." + std::to_string(n - 1) + ")");
    }
    if (seen[std::size_t(c)]++) throw OptionError("spiral.order", "names cylinder " + std::to_string(c) + " twice");
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!adjacent(adjacency, order[k - 1], order[k])) {
      throw OptionError("spiral.order", "goes from cylinder " + std::to_string(order[k - 1]) + " to cylinder " +
                                            std::to_string(order[k]) + ", which do not touch (adjacency: " +
                                            graph_text(adjacency) + ")");
    }
  }
}

void check_passing(const std::vector<double>& passing, std::size_t n) {
  if (passing.empty()) return;
  if (n < 2 || passing.size() != n - 1) {
    throw OptionError("spiral.passing", "needs one per crossing (" + std::to_string(n ? n - 1 : 0) + "), got " +
                                            std::to_string(passing.size()));
  }
  for (double t : passing) {
    if (!(t >= 0 && t <= 1)) {
      throw OptionError("spiral.passing", "passing points are fractions of an interface, in [0, 1] (got " +
                                              short_number(t) + ")");
    }
  }
}

} // namespace

void SpiralOptions::validate(const std::vector<std::vector<int>>& adjacency) const {
  const std::size_t n = adjacency.size();
  if (!(width >= 0) || !std::isfinite(width)) {
    throw OptionError("spiral.width", "the ribbon width must be positive (got " + short_number(width) + ")");
  }
  check_windings(windings, width, n);
  const bool all_windings =
      !windings.empty() && std::all_of(windings.begin(), windings.end(), [](double w) { return w > 0; });
  if (!all_windings && !(width > 0)) {
    throw OptionError("spiral.width", "the ribbon width must be positive (got " + short_number(width) + ")");
  }
  check_order(order, adjacency);
  check_passing(passing, n);
  if (!(sample_spacing >= 0) || !std::isfinite(sample_spacing)) {
    throw OptionError("spiral.sample_spacing", "must be 0 (pick one) or positive (got " +
                                                   short_number(sample_spacing) + ")");
  }
  if (smoothing_steps < 0) throw OptionError("spiral.smoothing_steps", "must be 0 (none) or positive");
  if (!(smoothing_shift >= 0 && smoothing_shift <= 0.5)) {
    throw OptionError("spiral.smoothing_shift", "must be a fraction of the spacing in [0, 0.5] (got " +
                                                    short_number(smoothing_shift) + ")");
  }
}

void SpiralOptions::validate(const CylinderAtlas& atlas) const { validate(atlas.adjacency()); }

std::vector<int> default_order(const CylinderAtlas& atlas) { return default_order(atlas.adjacency()); }

std::vector<int> default_order(const std::vector<std::vector<int>>& adjacency) {
  const int n = int(adjacency.size());
  if (n == 0) throw Error("there are no cylinders to order");
  std::vector<int> degree(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) degree[std::size_t(i)] = int(adjacency[std::size_t(i)].size());
  const int leaves = int(std::count(degree.begin(), degree.end(), 1));
  std::vector<int> starts(static_cast<std::size_t>(n));
  std::iota(starts.begin(), starts.end(), 0);
  std::stable_sort(starts.begin(), starts.end(), [&](int a, int b) { return degree[std::size_t(a)] < degree[std::size_t(b)]; });

  std::vector<int> path;
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  long budget = 2000000; // Hamiltonian path is NP-hard; cylinder graphs are small and sparse
  bool want_leaf_end = false;
  std::function<bool(int)> extend = [&](int v) -> bool {
    if (--budget < 0) return false;
    path.push_back(v);
    used[std::size_t(v)] = 1;
    if (int(path.size()) == n && (!want_leaf_end || degree[std::size_t(v)] <= 1)) return true;
    std::vector<int> next;
    for (int u : adjacency[std::size_t(v)]) if (!used[std::size_t(u)]) next.push_back(u);
    // Warnsdorff: go to the neighbour with the fewest free neighbours first.
    auto free_degree = [&](int u) {
      int k = 0;
      for (int w : adjacency[std::size_t(u)]) k += !used[std::size_t(w)];
      return k;
    };
    std::stable_sort(next.begin(), next.end(), [&](int a, int b) { return free_degree(a) < free_degree(b); });
    for (int u : next) if (extend(u)) return true;
    path.pop_back();
    used[std::size_t(v)] = 0;
    return false;
  };
  for (bool leaf_end : {true, false}) {
    if (leaf_end && leaves < 2) continue;
    want_leaf_end = leaf_end;
    for (int s : starts) {
      if (leaf_end && degree[std::size_t(s)] != 1) continue;
      if (extend(s)) return path;
    }
  }
  throw Error("no traversal visits every cylinder exactly once along shared interfaces (cylinder adjacency: " +
              graph_text(adjacency) + "); change the decomposition, or merge cylinders");
}

double windings_for_width(double period, double height, double width, bool fermat, int cylinder) {
  // A line with w windings on a strip of width l and height h has adjacent windings
  // l h / sqrt((w l)^2 + h^2) apart; a Fermat pair interleaves two lines, halving that.
  const double spacing = fermat ? 2 * width : width;
  if (!(spacing < period)) {
    std::ostringstream s;
    s << "the ribbon width " << width << " is too wide for cylinder " << cylinder << " (loop length " << period
      << (fermat ? ", which must exceed twice the width for its Fermat pair" : "") << "); choose a smaller one";
    throw OptionError("spiral.width", s.str());
  }
  return height / spacing * std::sqrt(1 - (spacing / period) * (spacing / period));
}

} // namespace zipit
