#include "zipit/param/detail/reduced_hessian.hpp"

#include <algorithm>

namespace zipit::detail {

ReducedHessian::ReducedHessian(const RestTriangles& rest, const Eigen::SparseMatrix<double>& N) : rest_(rest) {
  Nr_ = N;
  Nr_.makeCompressed();
  build_pattern(int(N.cols()));
  map_terms();
  diagonal_.resize(std::size_t(H_.cols()));
  for (Eigen::Index j = 0; j < H_.cols(); ++j) diagonal_[std::size_t(j)] = value_index(int(j), int(j));
}

void ReducedHessian::clear() { std::fill(H_.valuePtr(), H_.valuePtr() + H_.nonZeros(), 0.0); }

void ReducedHessian::add(std::size_t t, const Local& local) {
  double* values = H_.valuePtr();
  for (int rs = 0; rs < 36; ++rs) {
    const int index = simple_[t][std::size_t(rs)];
    if (index >= 0) values[index] += local(rs / 6, rs % 6);
  }
  if (slot_[t] >= 0) extra_locals_[std::size_t(slot_[t])] = local;
}

void ReducedHessian::finish() {
  double* values = H_.valuePtr();
  for (const Extra& e : extra_) {
    values[e.value] += e.factor * extra_locals_[std::size_t(slot_[std::size_t(e.triangle)])](e.rs / 6, e.rs % 6);
  }
}

void ReducedHessian::add_to_diagonal(double mu) {
  for (int index : diagonal_) H_.valuePtr()[index] += mu;
}

double ReducedHessian::mean_diagonal() const {
  double s = 0;
  for (int index : diagonal_) s += H_.valuePtr()[index];
  return diagonal_.empty() ? 1.0 : s / double(diagonal_.size());
}

Eigen::Index ReducedHessian::var(std::size_t t, int local) const {
  return 2 * rest_.corners[t][std::size_t(local / 2)] + local % 2;
}

// A plain free variable: its row of N is a single 1.
bool ReducedHessian::simple(std::size_t t, int local) const {
  const Eigen::Index x = var(t, local);
  return row_end(x) - row_begin(x) == 1 && Nr_.valuePtr()[row_begin(x)] == 1.0;
}

// Every term N_ra N_sb of every local entry (r, s), as f(t, 6 r + s, a, b, N_ra N_sb), a >= b.
template <class F> void ReducedHessian::for_each_term(F&& f) const {
  const int* col = Nr_.innerIndexPtr();
  const double* coef = Nr_.valuePtr();
  for (std::size_t t = 0; t < rest_.area.size(); ++t) {
    for (int r = 0; r < 6; ++r) {
      const Eigen::Index xr = var(t, r);
      for (int s = 0; s < 6; ++s) {
        const Eigen::Index xs = var(t, s);
        for (int i = row_begin(xr); i < row_end(xr); ++i) {
          for (int j = row_begin(xs); j < row_end(xs); ++j) {
            if (col[i] >= col[j]) f(t, 6 * r + s, col[i], col[j], coef[i] * coef[j]);
          }
        }
      }
    }
  }
}

// The lower triangle's pattern, column by column: the rows a >= b that share a triangle with b.
// Built with a marker per row instead of sorting all ~21 entries per triangle (setFromTriplets
// took 90 ms of a 30k-face tube's 480 ms solve).
void ReducedHessian::build_pattern(int n) {
  const int* col = Nr_.innerIndexPtr();
  std::vector<int> first(std::size_t(n) + 1, 0), triangles;
  auto for_each_column = [&](std::size_t t, auto&& f) {
    for (int r = 0; r < 6; ++r) {
      const Eigen::Index x = var(t, r);
      for (int i = row_begin(x); i < row_end(x); ++i) f(col[i]);
    }
  };
  for (std::size_t t = 0; t < rest_.area.size(); ++t) for_each_column(t, [&](int b) { ++first[std::size_t(b) + 1]; });
  for (int b = 0; b < n; ++b) first[std::size_t(b) + 1] += first[std::size_t(b)];
  triangles.resize(std::size_t(first.back()));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (std::size_t t = 0; t < rest_.area.size(); ++t) {
    for_each_column(t, [&](int b) { triangles[std::size_t(fill[std::size_t(b)]++)] = int(t); });
  }
  std::vector<int> outer(std::size_t(n) + 1, 0), inner, mark(std::size_t(n), -1);
  inner.reserve(std::size_t(8 * n));
  for (int b = 0; b < n; ++b) {
    const std::size_t column_start = inner.size();
    for (int k = first[std::size_t(b)]; k < first[std::size_t(b) + 1]; ++k) {
      for_each_column(std::size_t(triangles[std::size_t(k)]), [&](int a) {
        if (a >= b && mark[std::size_t(a)] != b) {
          mark[std::size_t(a)] = b;
          inner.push_back(a);
        }
      });
    }
    std::sort(inner.begin() + std::ptrdiff_t(column_start), inner.end());
    outer[std::size_t(b) + 1] = int(inner.size());
  }
  H_.resize(n, n);
  H_.resizeNonZeros(Eigen::Index(inner.size()));
  std::copy(outer.begin(), outer.end(), H_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), H_.innerIndexPtr());
  std::fill(H_.valuePtr(), H_.valuePtr() + inner.size(), 0.0);
}

// Where each local entry goes: straight into one value for triangles of plain free variables,
// otherwise as weighted terms applied by finish(), for which add() keeps the triangle's block.
void ReducedHessian::map_terms() {
  simple_.assign(rest_.area.size(), {});
  for (auto& s : simple_) s.fill(-1);
  for_each_term([&](std::size_t t, int rs, int a, int b, double factor) {
    const int index = value_index(a, b);
    const int r = rs / 6, s = rs % 6;
    if (factor == 1.0 && simple(t, r) && simple(t, s)) simple_[t][std::size_t(rs)] = index;
    else extra_.push_back({int(t), rs, index, factor});
  });
  slot_.assign(rest_.area.size(), -1);
  int kept = 0;
  for (const Extra& e : extra_) {
    int& slot = slot_[std::size_t(e.triangle)];
    if (slot < 0) slot = kept++;
  }
  extra_locals_.resize(std::size_t(kept));
}

int ReducedHessian::value_index(int row, int col) const {
  const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[col];
  const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[col + 1];
  return int(std::lower_bound(begin, end, row) - H_.innerIndexPtr());
}

} // namespace zipit::detail
