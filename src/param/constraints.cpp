#include "zipit/param/constraints.hpp"

#include "zipit/decompose/interface_copies.hpp"

#include <algorithm>
#include <cmath>

namespace zipit {

UvLayout uv_layout(const Decomposition& d) {
  UvLayout layout;
  layout.offset.push_back(0);
  for (const Cylinder& c : d.cylinders) {
    layout.offset.push_back(layout.offset.back() + c.cut.mesh.number_of_vertices());
  }
  return layout;
}

Eigen::SparseMatrix<double> ConstraintSystem::matrix() const {
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (auto [i, c] : rows[r].entries) triplets.emplace_back(Eigen::Index(r), Eigen::Index(i), c);
  }
  Eigen::SparseMatrix<double> C(Eigen::Index(rows.size()), Eigen::Index(2 * layout.vertex_count()));
  C.setFromTriplets(triplets.begin(), triplets.end());
  return C;
}


ConstraintSystem build_constraints(const Mesh& mesh, const Decomposition& d) {
  ConstraintSystem s;
  s.layout = uv_layout(d);
  const UvLayout& L = s.layout;
  for (const Cylinder& c : d.cylinders) {
    const int i = c.label;
    const CutCylinder& cut = c.cut;
    // [Cyl] eq. 2: x^A_j - x^A_{j-1} = x^B_j - x^B_{j-1}, for both coordinates.
    for (std::size_t j = 1; j < cut.seam_a.size(); ++j) {
      for (int axis = 0; axis < 2; ++axis) {
        s.rows.push_back({ConstraintKind::cyl, i,
                          {{L.x(i, cut.seam_a[j]) + axis, 1.0}, {L.x(i, cut.seam_a[j - 1]) + axis, -1.0},
                           {L.x(i, cut.seam_b[j]) + axis, -1.0}, {L.x(i, cut.seam_b[j - 1]) + axis, 1.0}}});
      }
    }
    // [Str] eq. 3: consecutive loop vertices at the same height.
    for (const auto* loop : {&cut.open_loop, &cut.far_loop}) {
      for (std::size_t k = 1; k < loop->size(); ++k) {
        s.rows.push_back({ConstraintKind::str, i, {{L.y(i, (*loop)[k]), 1.0}, {L.y(i, (*loop)[k - 1]), -1.0}}});
      }
    }
  }
  // [Int] eq. 4 per interface edge u -> v (P's side): the copies' edge vectors are opposite,
  // x^P_v - x^P_u + x^Q_v - x^Q_u = 0.
  const std::vector<std::vector<InterfaceEdgeCopies>> copies = interface_edge_copies(mesh, d);
  for (std::size_t i = 0; i < d.interfaces.size(); ++i) {
    const int P = d.interfaces[i].cylinder_a, Q = d.interfaces[i].cylinder_b;
    for (const InterfaceEdgeCopies& e : copies[i]) {
      const Vertex pu = e.a[0], pv = e.a[1], qu = e.b[0], qv = e.b[1];
      for (int axis = 0; axis < 2; ++axis) {
        s.rows.push_back({ConstraintKind::intr, P,
                          {{L.x(P, pv) + axis, 1.0}, {L.x(P, pu) + axis, -1.0},
                           {L.x(Q, qv) + axis, 1.0}, {L.x(Q, qu) + axis, -1.0}}});
      }
    }
  }
  // Gauge: the energy does not see translations; pin each cylinder's first seam copy.
  for (const Cylinder& c : d.cylinders) {
    s.rows.push_back({ConstraintKind::gauge, c.label, {{L.x(c.label, c.cut.seam_b[0]), 1.0}}});
    s.rows.push_back({ConstraintKind::gauge, c.label, {{L.y(c.label, c.cut.seam_b[0]), 1.0}}});
  }
  return s;
}

ReducedBasis eliminate(const ConstraintSystem& system, double tolerance) {
  using Term = std::pair<std::size_t, double>;
  const std::size_t n = 2 * system.layout.vertex_count();
  std::vector<char> dependent(n, 0);
  std::vector<std::vector<Term>> expression(n); // for dependent variables, in free variables
  std::vector<std::vector<std::size_t>> used_by(n); // free variable -> dependents using it (may be stale)

  auto uses = [&](std::size_t dep, std::size_t var) {
    for (const Term& t : expression[dep]) if (t.first == var) return true;
    return false;
  };
  auto live_uses = [&](std::size_t var) {
    std::size_t count = 0;
    for (std::size_t dep : used_by[var]) count += dependent[dep] && uses(dep, var);
    return count;
  };
  // a += factor * b, merging terms and dropping cancelled ones.
  auto axpy = [&](std::vector<Term>& a, double factor, const std::vector<Term>& b) {
    for (const Term& t : b) {
      auto it = std::find_if(a.begin(), a.end(), [&](const Term& x) { return x.first == t.first; });
      if (it == a.end()) a.push_back({t.first, factor * t.second});
      else it->second += factor * t.second;
    }
    a.erase(std::remove_if(a.begin(), a.end(), [&](const Term& x) { return std::abs(x.second) <= tolerance; }),
            a.end());
  };

  ReducedBasis basis;
  for (const ConstraintRow& row : system.rows) {
    std::vector<Term> r;
    for (auto [var, coef] : row.entries) {
      if (dependent[var]) axpy(r, coef, expression[var]);
      else axpy(r, coef, {{var, 1.0}});
    }
    if (r.empty()) {
      ++basis.redundant_rows;
      continue;
    }
    // Pivot: the variable fewest expressions use (keeps them short), then the largest coefficient.
    std::size_t best = 0, best_uses = std::size_t(-1);
    for (std::size_t k = 0; k < r.size(); ++k) {
      const std::size_t u = live_uses(r[k].first);
      if (u < best_uses || (u == best_uses && std::abs(r[k].second) > std::abs(r[best].second))) {
        best = k;
        best_uses = u;
      }
    }
    const auto [pivot, pc] = r[best];
    std::vector<Term> expr;
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (k != best) expr.push_back({r[k].first, -r[k].second / pc});
    }
    for (std::size_t dep : used_by[pivot]) {
      if (!dependent[dep]) continue;
      auto it = std::find_if(expression[dep].begin(), expression[dep].end(), [&](const Term& t) { return t.first == pivot; });
      if (it == expression[dep].end()) continue;
      const double factor = it->second;
      expression[dep].erase(it);
      axpy(expression[dep], factor, expr);
      for (const Term& t : expr) used_by[t.first].push_back(dep);
    }
    used_by[pivot].clear();
    dependent[pivot] = 1;
    for (const Term& t : expr) used_by[t.first].push_back(pivot);
    expression[pivot] = std::move(expr);
  }

  std::vector<Eigen::Index> column(n, -1);
  for (std::size_t v = 0; v < n; ++v) {
    if (!dependent[v]) {
      column[v] = Eigen::Index(basis.free_variables.size());
      basis.free_variables.push_back(v);
    }
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(n + 4 * system.rows.size());
  for (std::size_t v = 0; v < n; ++v) {
    if (!dependent[v]) triplets.emplace_back(Eigen::Index(v), column[v], 1.0);
    else for (const Term& t : expression[v]) triplets.emplace_back(Eigen::Index(v), column[t.first], t.second);
  }
  basis.N.resize(Eigen::Index(n), Eigen::Index(basis.free_variables.size()));
  basis.N.setFromTriplets(triplets.begin(), triplets.end());
  return basis;
}

} // namespace zipit
