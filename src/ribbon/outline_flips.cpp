#include "zipit/ribbon/detail/outline_flips.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "zipit/ribbon/detail/polygon_fill.hpp"

namespace zipit::detail {

namespace {

using Edge2 = std::pair<int, int>;
Edge2 key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

double angle_at(const Eigen::Vector3d& v, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d x = a - v, y = b - v;
  const double nx = x.norm(), ny = y.norm();
  if (!(nx > 0 && ny > 0)) return 0;
  return std::acos(std::clamp(x.dot(y) / (nx * ny), -1.0, 1.0));
}

} // namespace

std::size_t flip_for_smooth_outline(const std::vector<Eigen::Vector3d>& P, std::vector<std::array<int, 3>>& tris,
                                    const std::vector<std::array<std::size_t, 2>>& rulings,
                                    const std::vector<char>& corners) {
  const int n = int(P.size());
  if (n < 4) return 0;
  std::set<Edge2> fixed;
  for (const auto& r : rulings) fixed.insert(key(int(r[0]), int(r[1])));
  // Per vertex its angle sum; per edge the (one or two) triangles on it.
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::map<Edge2, std::vector<std::size_t>> faces;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& c = tris[t];
    for (int i = 0; i < 3; ++i) {
      const int v = c[std::size_t(i)], a = c[std::size_t((i + 1) % 3)], b = c[std::size_t((i + 2) % 3)];
      sum[std::size_t(v)] += angle_at(P[std::size_t(v)], P[std::size_t(a)], P[std::size_t(b)]);
      faces[key(v, a)].push_back(t);
    }
  }
  // Per vertex the mean of its two boundary edges' lengths (the cycle's neighbours).
  std::vector<double> len(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const double l = 0.5 * ((P[std::size_t(v)] - P[std::size_t((v + 1) % n)]).norm() +
                            (P[std::size_t(v)] - P[std::size_t((v + n - 1) % n)]).norm());
    len[std::size_t(v)] = std::max(l, 1e-9);
  }
  // A corner keeps its turn (a flip must not dump the turn of a region there); every other
  // vertex is held to a straight outline.
  const double pi = std::acos(-1.0);
  const std::vector<double> start = sum;
  auto energy = [&](int v, double s) {
    const double k = (corners[std::size_t(v)] ? start[std::size_t(v)] - s : pi - s) / len[std::size_t(v)];
    return k * k;
  };
  auto third = [&](std::size_t t, int a, int b) {
    for (int c : tris[t]) {
      if (c != a && c != b) return c;
    }
    return -1;
  };
  std::size_t flips = 0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    std::size_t this_sweep = 0;
    std::vector<Edge2> edges;
    for (const auto& [e, f] : faces) {
      if (f.size() == 2 && !fixed.count(e)) edges.push_back(e);
    }
    for (const Edge2& e : edges) {
      const auto it = faces.find(e);
      if (it == faces.end() || it->second.size() != 2) continue;
      const std::size_t t0 = it->second[0], t1 = it->second[1];
      const int a = e.first, b = e.second, c = third(t0, a, b), d = third(t1, a, b);
      if (c < 0 || d < 0 || faces.count(key(c, d))) continue;
      const Eigen::Vector3d &pa = P[std::size_t(a)], &pb = P[std::size_t(b)], &pc = P[std::size_t(c)],
                            &pd = P[std::size_t(d)];
      if (degenerate_triangle(pa, pc, pd) || degenerate_triangle(pb, pc, pd)) continue;
      // The four corners' angle sums before and after the flip.
      const double na = sum[std::size_t(a)] - angle_at(pa, pb, pc) - angle_at(pa, pb, pd) + angle_at(pa, pc, pd);
      const double nb = sum[std::size_t(b)] - angle_at(pb, pa, pc) - angle_at(pb, pa, pd) + angle_at(pb, pc, pd);
      const double nc = sum[std::size_t(c)] - angle_at(pc, pa, pb) + angle_at(pc, pa, pd) + angle_at(pc, pb, pd);
      const double nd = sum[std::size_t(d)] - angle_at(pd, pa, pb) + angle_at(pd, pa, pc) + angle_at(pd, pb, pc);
      const double before = energy(a, sum[std::size_t(a)]) + energy(b, sum[std::size_t(b)]) +
                            energy(c, sum[std::size_t(c)]) + energy(d, sum[std::size_t(d)]);
      const double after = energy(a, na) + energy(b, nb) + energy(c, nc) + energy(d, nd);
      if (!(after < before * (1 - 1e-9) - 1e-12)) continue;
      sum[std::size_t(a)] = na, sum[std::size_t(b)] = nb, sum[std::size_t(c)] = nc, sum[std::size_t(d)] = nd;
      // Retire the old edge's two triangles, make the two across c-d in their slots.
      auto drop = [&](const Edge2& k, std::size_t t) {
        auto& f = faces[k];
        f.erase(std::remove(f.begin(), f.end(), t), f.end());
      };
      for (std::size_t t : {t0, t1}) {
        const auto& old = tris[t];
        for (int i = 0; i < 3; ++i) drop(key(old[std::size_t(i)], old[std::size_t((i + 1) % 3)]), t);
      }
      faces.erase(e);
      std::array<int, 3> x{a, c, d}, y{b, c, d};
      std::sort(x.begin(), x.end());
      std::sort(y.begin(), y.end());
      tris[t0] = x;
      tris[t1] = y;
      for (std::size_t t : {t0, t1}) {
        const auto& nw = tris[t];
        for (int i = 0; i < 3; ++i) faces[key(nw[std::size_t(i)], nw[std::size_t((i + 1) % 3)])].push_back(t);
      }
      ++this_sweep;
    }
    flips += this_sweep;
    if (this_sweep == 0) break;
  }
  return flips;
}

} // namespace zipit::detail
