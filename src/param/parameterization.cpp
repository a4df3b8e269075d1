#include "zipit/param/parameterization.hpp"

#include <mutex>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef ZIPIT_HAVE_CHOLMOD
#include <dlfcn.h>

#include <Eigen/CholmodSupport>
#endif
#ifdef ZIPIT_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif

#include <CGAL/boost/graph/helpers.h>

#include "zipit/param/detail/openmp_inline.hpp"
#include "zipit/param/detail/symmetric_dirichlet_kernel.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/param/symmetric_dirichlet.hpp"

namespace zipit {

void ParamOptions::validate() const {
  if (max_iterations < 0) throw Error("parameterization: max_iterations must be >= 0");
  if (!(relative_tolerance > 0)) throw Error("parameterization: relative_tolerance must be positive");
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double distance(const Mesh& m, Vertex a, Vertex b) { return std::sqrt(CGAL::squared_distance(m.point(a), m.point(b))); }

// Cumulative arc length along a cut-mesh vertex path, normalized to [0, 1].
std::vector<double> arc_fractions(const Mesh& m, const std::vector<Vertex>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) s[k] = s[k - 1] + distance(m, path[k - 1], path[k]);
  for (double& x : s) x /= s.back();
  return s;
}

// Debian's serial OpenBLAS, which CHOLMOD and UMFPACK call, is not safe to enter from two threads
// at once (two pipelines on two threads gave different results, and CHOLMOD "not positive
// definite"), so their calls are serialized process-wide; everything else runs concurrently.
std::unique_lock<std::mutex> lock_suitesparse() {
#if defined(ZIPIT_HAVE_CHOLMOD) || defined(ZIPIT_HAVE_UMFPACK)
  static std::mutex suitesparse;
  return std::unique_lock<std::mutex>(suitesparse);
#else
  return {};
#endif
}

class CholeskySolver {
public:
  const char* name() const {
#ifdef ZIPIT_HAVE_CHOLMOD
    return "cholmod";
#else
    return "eigen-simplicial-ldlt";
#endif
  }
  void analyze(const Eigen::SparseMatrix<double>& H) {
    const auto lock = lock_suitesparse();
    const SerialOpenMP serial;
    solver_.analyzePattern(H);
  }
  bool factorize(const Eigen::SparseMatrix<double>& H) {
    const auto lock = lock_suitesparse();
    const SerialOpenMP serial;
    solver_.factorize(H);
    return solver_.info() == Eigen::Success;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    const auto lock = lock_suitesparse();
    const SerialOpenMP serial;
    return solver_.solve(b);
  }

private:
#ifdef ZIPIT_HAVE_CHOLMOD
  // Debian's CHOLMOD runs each supernode in an OpenMP region with a fixed team of four threads.
  // On a two-core machine they spin and wake each other through the kernel for every supernode:
  // a 33k-face T took 3.6 s instead of 2.7 s. While CHOLMOD runs (under the lock above), its
  // regions run inline on the calling thread (detail/openmp_inline.hpp: even a one-thread team
  // costs a system call per supernode); where they still reach the runtime (inside a caller's
  // own parallel region) they are made inactive. The OpenMP runtime is looked up at run time:
  // it is CHOLMOD's dependency, not zipit's, and may be absent.
  class SerialOpenMP {
  public:
    SerialOpenMP() {
      if (api().set && api().get) {
        saved_ = api().get();
        api().set(0);
      }
    }
    ~SerialOpenMP() {
      if (saved_ >= 0) api().set(saved_);
    }
    SerialOpenMP(const SerialOpenMP&) = delete;
    SerialOpenMP& operator=(const SerialOpenMP&) = delete;

  private:
    struct Api {
      void (*set)(int) = nullptr;
      int (*get)() = nullptr;
    };
    static const Api& api() {
      static const Api functions = [] {
        Api a;
        a.set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
        a.get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
        return a;
      }();
      return functions;
    }
    int saved_ = -1;
    detail::InlineOpenMPRegions inline_;
  };
#else
  struct SerialOpenMP {};
#endif

#ifdef ZIPIT_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
#endif
};

enum class TutteWeights { uniform, mean_value };

// Tutte embedding of one cut cylinder onto the rectangle [0, l] x [0, h] with the seam
// periodic: the two copies of an inner seam vertex share one unknown, offset by (l, 0). Any
// positive weights give an embedding (Tutte, Floater): uniform ones, or Floater's mean value
// weights, which follow the mesh's geometry.
void tutte_cylinder(const Cylinder& c, double l, double h, bool uniform_far, TutteWeights weights,
                    Eigen::Ref<Eigen::VectorXd> X) {
  const Mesh& m = c.cut.mesh;
  const std::size_t nv = m.number_of_vertices();
  std::vector<Eigen::Vector2d> fixed(nv);
  std::vector<char> is_fixed(nv, 0);
  std::vector<Eigen::Index> rep(nv, -1);   // unknown index of the vertex (a copies share b's)
  std::vector<double> shift(nv, 0.0);      // x offset of the vertex relative to its unknown
  const auto open_s = arc_fractions(m, c.cut.open_loop);
  for (std::size_t k = 0; k < c.cut.open_loop.size(); ++k) {
    fixed[c.cut.open_loop[k].idx()] = {l * open_s[k], 0.0};
    is_fixed[c.cut.open_loop[k].idx()] = 1;
  }
  const auto far_s = arc_fractions(m, c.cut.far_loop);
  const std::size_t far_edges = c.cut.far_loop.size() - 1;
  for (std::size_t k = 0; k < c.cut.far_loop.size(); ++k) {
    // Transition loops get edges of one common length so the Int rows hold.
    const double t = uniform_far ? double(k) / double(far_edges) : far_s[k];
    fixed[c.cut.far_loop[k].idx()] = {l * (1.0 - t), h};
    is_fixed[c.cut.far_loop[k].idx()] = 1;
  }
  Eigen::Index unknowns = 0;
  for (std::size_t j = 0; j < c.cut.seam_b.size(); ++j) {
    const Vertex b = c.cut.seam_b[j], a = c.cut.seam_a[j];
    if (is_fixed[b.idx()]) continue;
    rep[b.idx()] = rep[a.idx()] = unknowns++;
    shift[a.idx()] = l;
  }
  for (Vertex v : m.vertices()) {
    if (!is_fixed[v.idx()] && rep[v.idx()] < 0) rep[v.idx()] = unknowns++;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
  const bool mvc = weights == TutteWeights::mean_value;
  for (Vertex v : m.vertices()) {
    if (is_fixed[v.idx()]) continue;
    const Eigen::Index row = rep[v.idx()];
    for (Halfedge h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      const Vertex w = m.source(h);
      double weight = 1;
      if (mvc) {
        // (tan(a/2) + tan(b/2)) / |vw|, a and b the angles at v beside the edge.
        auto angle_at_v = [&](Vertex other) {
          const auto p = m.point(v), q = m.point(w), r = m.point(other);
          const Eigen::Vector3d e1(q.x() - p.x(), q.y() - p.y(), q.z() - p.z()), e2(r.x() - p.x(), r.y() - p.y(), r.z() - p.z());
          return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
        };
        double t = 0;
        if (!m.is_border(h)) t += std::tan(0.5 * angle_at_v(m.target(m.next(h))));
        if (!m.is_border(m.opposite(h))) t += std::tan(0.5 * angle_at_v(m.source(m.prev(m.opposite(h)))));
        weight = t / distance(m, v, w);
      }
      // (X_w + shift_w) - (X_v + shift_v) summed to zero.
      triplets.emplace_back(row, row, weight); // the negated (positive definite) Laplacian
      rhs(row, 0) -= weight * shift[v.idx()];
      if (is_fixed[w.idx()]) {
        rhs.row(row) += weight * fixed[w.idx()].transpose();
      } else {
        triplets.emplace_back(row, rep[w.idx()], -weight);
        rhs(row, 0) += weight * shift[w.idx()];
      }
    }
  }
  Eigen::MatrixXd sol(unknowns, 2);
  if (unknowns > 0) {
    Eigen::SparseMatrix<double> A(unknowns, unknowns);
    A.setFromTriplets(triplets.begin(), triplets.end());
    if (mvc) { // mean value weights are not symmetric
      // UMFPACK, when SuiteSparse has it, factorizes these about twice as fast as Eigen's
      // SparseLU (T 310k: start 2.0 -> 1.1 s).
#ifdef ZIPIT_HAVE_UMFPACK
      const auto lock = lock_suitesparse();
      Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu(A);
#else
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
#endif
      if (lu.info() != Eigen::Success) throw std::runtime_error("parameterization: Tutte system is singular");
      sol = lu.solve(rhs);
    } else {
      // Symmetric (seam edges count on both sides) and positive definite. CHOLMOD's supernodal
      // factorization when present: the 1M-face tube's start took 17 s with Eigen's simplicial one.
      CholeskySolver cholesky;
      cholesky.analyze(A);
      if (!cholesky.factorize(A)) throw std::runtime_error("parameterization: Tutte system is singular");
      for (int k = 0; k < 2; ++k) sol.col(k) = cholesky.solve(rhs.col(k));
    }
  }
  for (Vertex v : m.vertices()) {
    Eigen::Vector2d p = is_fixed[v.idx()] ? fixed[v.idx()]
                                          : Eigen::Vector2d(sol(rep[v.idx()], 0) + shift[v.idx()], sol(rep[v.idx()], 1));
    X.segment<2>(2 * Eigen::Index(v.idx())) = p;
  }
}

// Sum of A|J|^2 and A|J^-1|^2: scaling X by s changes the energy to s^2 a + s^-2 b.
std::pair<double, double> scale_terms(const RestTriangles& rest, const Eigen::VectorXd& X) {
  double a = 0, b = 0;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    const Eigen::Matrix2d J = triangle_jacobian(rest, t, X);
    const double det = J.determinant();
    a += rest.area[t] * J.squaredNorm();
    b += rest.area[t] * J.squaredNorm() / (det * det);
  }
  return {a, b};
}

// The normalized energy of X at its best uniform scale: min over s of s^2 a + s^-2 b is 2 sqrt(ab).
double scaled_energy(const RestTriangles& rest, const Eigen::VectorXd& X) {
  const auto [a, b] = scale_terms(rest, X);
  return std::isfinite(b) ? 2 * std::sqrt(a * b) / rest.total_area : std::numeric_limits<double>::infinity();
}

// One cylinder's start: where its uv sit in X, and where its triangles sit among all of them.
struct CylinderStart {
  Eigen::Index begin, size;
  std::size_t first_triangle, end_triangle;
};

// The map A = [[1, k], [0, t]] that, applied to a cylinder's uv before the global scale s,
// minimizes its symmetric Dirichlet energy. Such a map keeps everything the constraints ask of the
// start: both loops stay horizontal, horizontal edges (the loops' and so the interfaces') keep
// their lengths, and the two copies of a seam vertex (same height) keep their offset (l, 0). With
// J' = s A J: E = s^2 tr(A M1 A^T) + tr(A M2 A^T) / (s t)^2, M1 = sum A_t J J^T and
// M2 = sum A_t J J^T / det(J)^2; minimized over k and t in turn, each in closed form.
Eigen::Matrix2d best_shear_stretch(const RestTriangles& rest, const CylinderStart& c, const Eigen::VectorXd& X,
                                   double s) {
  Eigen::Matrix2d M1 = Eigen::Matrix2d::Zero(), M2 = Eigen::Matrix2d::Zero();
  for (std::size_t t = c.first_triangle; t < c.end_triangle; ++t) {
    const Eigen::Matrix2d J = triangle_jacobian(rest, t, X);
    const Eigen::Matrix2d JJ = rest.area[t] * J * J.transpose();
    const double det = J.determinant();
    M1 += JJ;
    M2 += JJ / (det * det);
  }
  double k = 0, t = 1;
  for (int sweep = 0; sweep < 8; ++sweep) {
    const Eigen::Matrix2d G = s * s * M1 + M2 / (s * s * t * t);
    k = -G(0, 1) / G(1, 1);
    // f(t) = const + s^2 M1_11 t^2 + (M2_00 + 2k M2_01 + k^2 M2_11) / (s^2 t^2)
    const double a2 = M2(0, 0) + 2 * k * M2(0, 1) + k * k * M2(1, 1);
    t = std::pow(a2 / M1(1, 1), 0.25) / s;
  }
  Eigen::Matrix2d A;
  A << 1, k, 0, t;
  return A.allFinite() && t > 0 ? A : Eigen::Matrix2d::Identity();
}

// The reduced Hessian N^T H N (lower triangle) with a fixed pattern and a precomputed map from
// each triangle's local 6x6 entries to its values, so every iteration only adds numbers.
class ReducedAssembler {
public:
  ReducedAssembler(const RestTriangles& rest, const Eigen::SparseMatrix<double>& N) : rest_(rest) {
    Nr_ = N;
    Nr_.makeCompressed();
    build_pattern(int(N.cols()));
    simple_.assign(rest.area.size(), {});
    for (auto& s : simple_) s.fill(-1);
    for_each_term([&](std::size_t t, int rs, int a, int b, double factor) {
      const int index = value_index(a, b);
      const int r = rs / 6, s = rs % 6;
      if (factor == 1.0 && simple(t, r) && simple(t, s)) simple_[t][std::size_t(rs)] = index;
      else extra_.push_back({int(t), rs, index, factor});
    });
    diagonal_.resize(std::size_t(H_.cols()));
    for (Eigen::Index j = 0; j < H_.cols(); ++j) diagonal_[std::size_t(j)] = value_index(int(j), int(j));
  }

  Eigen::SparseMatrix<double>& hessian() { return H_; }

  /// Adds one triangle's local Hessian (6x6, variables x0 y0 x1 y1 x2 y2).
  void clear() { std::fill(H_.valuePtr(), H_.valuePtr() + H_.nonZeros(), 0.0); }
  void add(std::size_t t, const Eigen::Matrix<double, 6, 6>& local) {
    double* values = H_.valuePtr();
    for (int rs = 0; rs < 36; ++rs) {
      const int index = simple_[t][std::size_t(rs)];
      if (index >= 0) values[index] += local(rs / 6, rs % 6);
    }
  }
  void add_extra(const std::vector<Eigen::Matrix<double, 6, 6>>& locals_of_extra_triangles,
                 const std::vector<int>& slot_of_triangle) {
    double* values = H_.valuePtr();
    for (const Extra& e : extra_) {
      values[e.value] += e.factor * locals_of_extra_triangles[std::size_t(slot_of_triangle[std::size_t(e.triangle)])](e.rs / 6, e.rs % 6);
    }
  }
  void add_to_diagonal(double mu) {
    for (int index : diagonal_) H_.valuePtr()[index] += mu;
  }
  double mean_diagonal() const {
    double s = 0;
    for (int index : diagonal_) s += H_.valuePtr()[index];
    return diagonal_.empty() ? 1.0 : s / double(diagonal_.size());
  }
  /// Triangles that need add_extra (some variable not a plain free variable).
  std::vector<int> extra_triangles() const {
    std::vector<int> t;
    for (const Extra& e : extra_) t.push_back(e.triangle);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
  }

private:
  struct Extra {
    int triangle, rs, value;
    double factor;
  };
  Eigen::Index var(std::size_t t, int local) const { return 2 * rest_.corners[t][std::size_t(local / 2)] + local % 2; }
  // The entries of row `x` of N: columns row_begin..row_end of Nr_'s arrays.
  int row_begin(Eigen::Index x) const { return Nr_.outerIndexPtr()[x]; }
  int row_end(Eigen::Index x) const { return Nr_.outerIndexPtr()[x + 1]; }
  bool simple(std::size_t t, int local) const {
    const Eigen::Index x = var(t, local);
    return row_end(x) - row_begin(x) == 1 && Nr_.valuePtr()[row_begin(x)] == 1.0;
  }
  template <class F> void for_each_term(F&& f) const {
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
  void build_pattern(int n) {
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
  int value_index(int row, int col) const {
    const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[col];
    const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[col + 1];
    return int(std::lower_bound(begin, end, row) - H_.innerIndexPtr());
  }

  const RestTriangles& rest_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> Nr_;
  Eigen::SparseMatrix<double> H_;
  std::vector<std::array<int, 36>> simple_;
  std::vector<Extra> extra_;
  std::vector<int> diagonal_;
};

// The start, and in `all` every cylinder's triangles indexed like it (built on the way, so
// parameterize() need not build them again).
Eigen::VectorXd start_and_triangles(const Decomposition& d, const UvLayout& layout, RestTriangles& all) {
  // One edge length for every transition loop, so both copies of an interface edge match.
  double transition_length = 0;
  std::size_t transition_edges = 0;
  for (const Cylinder& c : d.cylinders) {
    if (c.far_loop.kind == LoopKind::transition) {
      transition_length += c.far_loop.length;
      transition_edges += c.far_loop.halfedges.size();
    }
  }
  const double delta = transition_edges ? transition_length / double(transition_edges) : 0.0;
  Eigen::VectorXd X(2 * Eigen::Index(layout.vertex_count()));
  all = RestTriangles();
  std::vector<CylinderStart> starts;
  for (const Cylinder& c : d.cylinders) {
    const bool transition = c.far_loop.kind == LoopKind::transition;
    const double l = transition ? delta * double(c.far_loop.halfedges.size())
                                : 0.5 * (c.open_loop.length + c.far_loop.length);
    const Eigen::Index begin = 2 * Eigen::Index(layout.offset[c.label]);
    const Eigen::Index size = 2 * Eigen::Index(c.cut.mesh.number_of_vertices());
    auto start = X.segment(begin, size);
    tutte_cylinder(c, l, c.seam_length, transition, TutteWeights::uniform, start);
    // The uniform start is nearly isometric on regular meshes; where it is not (the T's
    // junctions squeeze it: energy 58 at 33k faces, 726 at 310k, growing with the resolution),
    // the mean value one often is far better (T: 6.3 at 33k), and Newton's first steps are no
    // longer held back by nearly flipped triangles. Both are embeddings in exact arithmetic; the
    // one with the lower energy (each at its best uniform scale) is kept. Where the uniform one
    // came out squeezed flat (round-off), a mean value start is only taken if it is sane: one
    // that is merely not flipped there (energy 1e11 on a long one-quad strip) cannot be repaired
    // by Newton, and the squeezed-start error tells the user what to fix.
    RestTriangles rest; // this cylinder's, indexed like `start`
    append_rest_triangles(c.cut.mesh, 0, rest);
    const double uniform_energy = scaled_energy(rest, start);
    if (uniform_energy > 4.4) {
      Eigen::VectorXd alternative(size);
      tutte_cylinder(c, l, c.seam_length, transition, TutteWeights::mean_value, alternative);
      const double energy = scaled_energy(rest, alternative);
      const bool sane = flipped_triangles(rest, start) == 0 || energy < 1e6;
      if (flipped_triangles(rest, alternative) == 0 && energy < uniform_energy && sane) start = alternative;
    }
    starts.push_back({begin, size, all.area.size(), all.area.size() + rest.area.size()});
    for (auto& corner : rest.corners) {
      for (Eigen::Index& v : corner) v += Eigen::Index(layout.offset[c.label]);
    }
    all.corners.insert(all.corners.end(), rest.corners.begin(), rest.corners.end());
    all.inverse_edges.insert(all.inverse_edges.end(), rest.inverse_edges.begin(), rest.inverse_edges.end());
    all.area.insert(all.area.end(), rest.area.begin(), rest.area.end());
    all.total_area += rest.total_area;
  }
  // The uniform scale s minimizing s^2 a + s^-2 b: s^4 = b / a. Left unscaled when a triangle
  // came out degenerate (b infinite), so the caller can still tell which ones.
  auto [a, b] = scale_terms(all, X);
  if (!std::isfinite(b)) return X;
  for (int round = 0; round < 3; ++round) {
    const double s = std::pow(b / a, 0.25);
    for (const CylinderStart& c : starts) {
      const Eigen::Matrix2d A = best_shear_stretch(all, c, X, s);
      auto x = X.segment(c.begin, c.size);
      for (Eigen::Index v = 0; v < c.size / 2; ++v) x.segment<2>(2 * v) = A * x.segment<2>(2 * v);
    }
    std::tie(a, b) = scale_terms(all, X);
  }
  X *= std::pow(b / a, 0.25);
  return X;
}

} // namespace

Eigen::VectorXd initial_parameterization(const Decomposition& d, const UvLayout& layout) {
  RestTriangles all;
  return start_and_triangles(d, layout, all);
}

namespace {

// What to tell the user when the Tutte start squeezed triangles flat. The uniform Tutte
// embedding of a cut cylinder is flip-free in exact arithmetic; in double precision it
// degenerates only where a long, thin strip of faces has every corner on one loop, which is laid
// out as one straight line: the strip is squeezed against it exponentially in its length.
std::string squeezed_message(const Decomposition& d, const RestTriangles& rest, const Eigen::VectorXd& X) {
  int count = 0;
  std::size_t first = 0;
  for (std::size_t t = 0; t < rest.area.size(); ++t) {
    if (!(triangle_jacobian(rest, t, X).determinant() > 0)) {
      if (count++ == 0) first = t;
    }
  }
  std::size_t local = first;
  const Cylinder* where = &d.cylinders.front();
  for (const Cylinder& c : d.cylinders) {
    where = &c;
    if (local < c.cut.mesh.number_of_faces()) break;
    local -= c.cut.mesh.number_of_faces();
  }
  return "parameterization: cylinder " + std::to_string(where->label) + " cannot be laid out flip-free: " +
         std::to_string(count) + " triangle" + (count == 1 ? " is" : "s are") + " squeezed flat, first near face " +
         std::to_string(where->cut.surface_face[local].idx()) +
         " of the mesh, where a long strip of the cylinder's faces, one or two faces wide, has all its "
         "corners on one of its boundary loops (each loop is laid out on a straight line); relabel the strip "
         "(give it to the region or hole beside it) or make it wider";
}

} // namespace

Parameterization parameterize(const Mesh& mesh, const Decomposition& d, const ParamOptions& options) {
  options.validate();
  for (const Cylinder& c : d.cylinders) {
    if (c.cut.mesh.number_of_faces() == 0) {
      throw Error("parameterization needs the cut cylinders: decompose with build_cut_meshes = true");
    }
  }
  Parameterization result;
  result.solver = options.solver == ParamSolver::newton ? "newton" : "slim";

  auto clock = Clock::now();
  const ConstraintSystem system = build_constraints(mesh, d);
  const ReducedBasis basis = eliminate(system);
  const Eigen::SparseMatrix<double>& N = basis.N;
  result.layout = system.layout;
  result.constraint_rows = system.rows.size();
  result.redundant_rows = basis.redundant_rows;
  result.free_variables = basis.free_variables.size();
  result.seconds_elimination = since(clock);

  clock = Clock::now();
  RestTriangles rest;
  Eigen::VectorXd X = start_and_triangles(d, system.layout, rest);
  if (flipped_triangles(rest, X) > 0) throw Error(squeezed_message(d, rest, X));
  Eigen::VectorXd z(Eigen::Index(basis.free_variables.size()));
  for (std::size_t j = 0; j < basis.free_variables.size(); ++j) z[Eigen::Index(j)] = X[Eigen::Index(basis.free_variables[j])];
  X = N * z; // exactly feasible
  result.seconds_init = since(clock);

  clock = Clock::now();
  ReducedAssembler assembler(rest, N);
  CholeskySolver cholesky;
  result.linear_solver = cholesky.name();
  const std::vector<int> extra_triangles = assembler.extra_triangles();
  std::vector<int> slot(rest.area.size(), -1);
  for (std::size_t k = 0; k < extra_triangles.size(); ++k) slot[std::size_t(extra_triangles[k])] = int(k);
  std::vector<Eigen::Matrix<double, 6, 6>> extra_locals(extra_triangles.size());
  bool analyzed = false;

  double E = symmetric_dirichlet_energy(rest, X);
  result.initial_energy = E;
  result.energy_history.push_back(E);
  Eigen::VectorXd grad(X.size()), model_grad(X.size());
  const double inv_area = 1.0 / rest.total_area;
  for (int it = 0; it < options.max_iterations; ++it) {
    // Assemble the true gradient and the model (projected Newton Hessian or SLIM proxy).
    grad.setZero();
    model_grad.setZero();
    assembler.clear();
    for (std::size_t t = 0; t < rest.area.size(); ++t) {
      const Eigen::Matrix2d J = triangle_jacobian(rest, t, X);
      const Eigen::Matrix<double, 4, 6> B = detail::jacobian_derivative(rest.inverse_edges[t]);
      Eigen::Vector4d g;
      Eigen::Matrix4d h;
      detail::symmetric_dirichlet_derivatives(J, true, g, h);
      const double w = rest.area[t] * inv_area;
      const Eigen::Matrix<double, 6, 1> gl = w * B.transpose() * g;
      Eigen::Matrix<double, 6, 6> hl;
      Eigen::Matrix<double, 6, 1> ml = gl;
      if (options.solver == ParamSolver::newton) {
        hl = w * B.transpose() * h * B;
      } else {
        // SLIM proxy w |W (J - R)|^2 with W = U diag(w_i) U^T, w_i^2 = (s+1)(s^2+1)/s^3, R = U V^T.
        const detail::Svd2 s = detail::svd2(J);
        Eigen::Vector2d wi;
        for (int k = 0; k < 2; ++k) {
          const double sk = k == 0 ? s.s1 : s.s2;
          wi[k] = std::sqrt((sk + 1) * (sk * sk + 1) / (sk * sk * sk));
        }
        const Eigen::Matrix2d W = s.U * wi.asDiagonal() * s.U.transpose();
        const Eigen::Matrix2d WtW = W.transpose() * W;
        const Eigen::Matrix2d R = s.U * s.V.transpose();
        Eigen::Matrix4d hj = Eigen::Matrix4d::Zero();
        for (int a = 0; a < 2; ++a)
          for (int c = 0; c < 2; ++c)
            for (int b = 0; b < 2; ++b) hj(2 * a + b, 2 * c + b) = 2 * WtW(a, c);
        const Eigen::Matrix2d G = 2 * WtW * (J - R);
        const Eigen::Vector4d gj(G(0, 0), G(0, 1), G(1, 0), G(1, 1));
        hl = w * B.transpose() * hj * B;
        ml = w * B.transpose() * gj;
      }
      for (int k = 0; k < 3; ++k) {
        grad.segment<2>(2 * rest.corners[t][std::size_t(k)]) += gl.segment<2>(2 * k);
        model_grad.segment<2>(2 * rest.corners[t][std::size_t(k)]) += ml.segment<2>(2 * k);
      }
      assembler.add(t, hl);
      if (slot[t] >= 0) extra_locals[std::size_t(slot[t])] = hl;
    }
    assembler.add_extra(extra_locals, slot);
    const Eigen::VectorXd gz = N.transpose() * model_grad;
    if (gz.norm() < 1e-14) {
      result.converged = true;
      break;
    }
    // Tiny shift for the directions the projected Hessian may leave flat; grows if needed.
    const double mu0 = 1e-10 * assembler.mean_diagonal();
    assembler.add_to_diagonal(mu0);
    if (!analyzed) {
      cholesky.analyze(assembler.hessian());
      analyzed = true;
    }
    double mu = mu0;
    while (!cholesky.factorize(assembler.hessian())) {
      assembler.add_to_diagonal(mu * 99);
      mu *= 100;
      if (mu > 1e6 * assembler.mean_diagonal()) throw std::runtime_error("parameterization: Hessian factorization failed");
    }
    const Eigen::VectorXd dX = N * cholesky.solve(-gz);
    const double slope = grad.dot(dX);
    if (!(slope < 0)) {
      result.converged = true; // no descent direction left: at a minimum to round-off
      break;
    }
    const double flip_free = max_flip_free_step(rest, X, dX);
    double alpha = std::min(1.0, 0.9 * flip_free);
    double E_new = symmetric_dirichlet_energy(rest, X + alpha * dX);
    while (E_new > E + 1e-4 * alpha * slope && alpha > 1e-14) {
      alpha *= 0.5;
      E_new = symmetric_dirichlet_energy(rest, X + alpha * dX);
    }
    // Where compressed triangles must grow, the |J^-1|^2 term softens along the step and Newton
    // undershoots (on the T the line minimum lies at 2 to 4 times the full step, iteration after
    // iteration). So after a full step the step is doubled while the energy keeps falling and no
    // triangle flips: T 33k 14 -> 10 iterations, bunny00 27 -> 22.
    while (alpha >= 1.0 && 2 * alpha <= 0.9 * flip_free && alpha < 64) {
      const double E_longer = symmetric_dirichlet_energy(rest, X + 2 * alpha * dX);
      if (!(E_longer < E_new)) break;
      alpha *= 2;
      E_new = E_longer;
    }
    if (!(E_new < E)) {
      result.converged = true;
      break;
    }
    X += alpha * dX;
    result.iterations = it + 1;
    result.energy_history.push_back(E_new);
    if (options.progress) options.progress({it + 1, E_new});
    const bool small = (E - E_new) < options.relative_tolerance * E;
    E = E_new;
    if (small) {
      result.converged = true;
      break;
    }
  }
  result.seconds_solve = since(clock);

  result.X = X;
  result.energy = E;
  result.flipped = flipped_triangles(rest, X);
  result.constraint_residual = (system.matrix() * X).cwiseAbs().maxCoeff();
  for (const Cylinder& c : d.cylinders) {
    CylinderParam p;
    const std::size_t base = system.layout.offset[c.label];
    for (std::size_t v = 0; v < c.cut.mesh.number_of_vertices(); ++v) p.uv.push_back(X.segment<2>(2 * Eigen::Index(base + v)));
    p.width = p.uv[c.cut.seam_a[0].idx()].x() - p.uv[c.cut.seam_b[0].idx()].x();
    p.height = p.uv[c.cut.far_loop[0].idx()].y() - p.uv[c.cut.open_loop[0].idx()].y();
    result.cylinders.push_back(std::move(p));
  }
  return result;
}

} // namespace zipit
