#include "zipit/spiral/detail/height_warp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <CGAL/boost/graph/iterator.h>

namespace zipit::detail {

namespace {

using Neighbours = std::vector<std::vector<std::pair<std::size_t, double>>>;

// The chart's edges with their 3D lengths, the seam copies joined at length 0.
Neighbours edge_graph(const AtlasChart& c) {
  const Mesh& m = c.mesh;
  Neighbours nbr(m.number_of_vertices());
  for (Edge e : m.edges()) {
    const Vertex a = m.vertex(e, 0), b = m.vertex(e, 1);
    const double len = std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
    nbr[a.idx()].push_back({b.idx(), len});
    nbr[b.idx()].push_back({a.idx(), len});
  }
  for (std::size_t j = 0; j < c.seam_a.size(); ++j) {
    nbr[c.seam_a[j].idx()].push_back({c.seam_b[j].idx(), 0.0});
    nbr[c.seam_b[j].idx()].push_back({c.seam_a[j].idx(), 0.0});
  }
  return nbr;
}

std::vector<double> distances(const Neighbours& nbr, const std::vector<Vertex>& sources) {
  std::vector<double> d(nbr.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (Vertex v : sources) {
    d[v.idx()] = 0;
    queue.push({0.0, v.idx()});
  }
  while (!queue.empty()) {
    const auto [dv, v] = queue.top();
    queue.pop();
    if (dv > d[v]) continue;
    for (const auto& [w, len] : nbr[v]) {
      if (dv + len < d[w]) {
        d[w] = dv + len;
        queue.push({d[w], w});
      }
    }
  }
  return d;
}

} // namespace

HeightWarp::HeightWarp(const AtlasChart& c, const UvLocator& locator, double step, int columns) {
  const Mesh& m = c.mesh;
  const std::size_t nv = m.number_of_vertices();
  const Neighbours nbr = edge_graph(c);
  const std::vector<double> d_open = distances(nbr, c.open_loop), d_far = distances(nbr, c.far_loop);
  y0_ = c.uv[c.open_loop[0].idx()].y();
  h_ = c.height;
  std::vector<double> phi(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const double sum = d_open[v] + d_far[v];
    phi[v] = y0_ + (sum > 0 ? h_ * d_open[v] / sum : 0);
  }
  tables_.resize(std::size_t(columns));
  for (int j = 0; j < columns; ++j) {
    std::vector<double>& t = tables_[std::size_t(j)];
    t.resize(samples_ + 1);
    for (int k = 0; k <= samples_; ++k) {
      const double y = y0_ + h_ * k / samples_;
      const auto where = locator.locate({j * step, y});
      double f = y;
      if (where) {
        f = 0;
        int corner = 0;
        for (Vertex v : CGAL::vertices_around_face(m.halfedge(where->face), m)) f += where->barycentric[corner++] * phi[v.idx()];
      }
      t[std::size_t(k)] = f;
    }
    t.front() = y0_;
    t.back() = y0_ + h_;
    for (int k = 1; k <= samples_; ++k) t[std::size_t(k)] = std::max(t[std::size_t(k)], t[std::size_t(k - 1)]);
  }
}

double HeightWarp::parameter_height(int column, double target) const {
  const std::vector<double>& t = tables_[std::size_t(column)];
  if (target <= t.front()) return y0_;
  if (target >= t.back()) return y0_ + h_;
  const std::size_t k = std::size_t(std::upper_bound(t.begin(), t.end(), target) - t.begin());
  const double a = t[k] > t[k - 1] ? (target - t[k - 1]) / (t[k] - t[k - 1]) : 0;
  return y0_ + h_ * (double(k - 1) + a) / samples_;
}

} // namespace zipit::detail
