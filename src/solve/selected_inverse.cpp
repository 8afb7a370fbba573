#include "selected_inverse.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "inertc/solve/solver.hpp"

// The reference BLAS/LAPACK interface (Fortran calling convention), as CHOLMOD itself calls it;
// Debian resolves libblas.so.3 and liblapack.so.3 to OpenBLAS when it is installed.
extern "C" {
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dsymm_(const char* side, const char* uplo, const int* m, const int* n, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta,
            double* c, const int* ldc);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
void dtrtri_(const char* uplo, const char* diag, const int* n, double* a, const int* lda,
             int* info);
void dlauum_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
}

namespace inertc {

namespace {

// Z on the pattern of L, from the last supernode to the first (the file's comment in the
// header). `z` may be `l` itself: each supernode's columns of L are copied (to L_JJ^-1 and Y)
// before Z's are written over them, and later supernodes' L is never read again.
void invert_on_pattern(const SupernodalLayout& pattern, const double* values, double* z_values) {
  const double one = 1.0, minus_one = -1.0, zero = 0.0;
  std::vector<double> inverse;  // L_JJ^-1, then Z_JJ
  std::vector<double> y;        // Y = L_RJ L_JJ^-1
  std::vector<double> z_rr;     // Z_RR gathered, lower triangle
  std::vector<int> relative;    // position of each row of R in an ancestor's row list
  for (int j = pattern.supernodes() - 1; j >= 0; --j) {
    const int first = pattern.first_column(j);
    const int nc = pattern.first_column(j + 1) - first;
    const int nrows = pattern.row_count(j);
    const int nr = nrows - nc;
    const int* r_rows = pattern.rows_of(j) + nc;
    const double* l = values + pattern.value_start(j);
    // Z_RJ is made where it is kept, below Z_JJ in Z's columns of this supernode (leading
    // dimension nrows): a buffer of its own was as large as L_RJ.
    double* z = z_values + pattern.value_start(j);
    double* z_rj = z + nc;

    inverse.assign(static_cast<std::size_t>(nc) * nc, 0.0);
    for (int c = 0; c < nc; ++c)
      for (int r = c; r < nc; ++r) inverse[c * nc + r] = l[c * nrows + r];
    int info = 0;
    dtrtri_("L", "N", &nc, inverse.data(), &nc, &info);
    if (info != 0) throw std::logic_error("selected inverse: singular diagonal block of L");

    if (nr > 0) {
      y.resize(static_cast<std::size_t>(nr) * nc);
      for (int c = 0; c < nc; ++c)
        std::copy(l + c * nrows + nc, l + (c + 1) * nrows, y.begin() + c * nr);
      dtrmm_("R", "L", "N", "N", &nr, &nc, &one, inverse.data(), &nc, y.data(), &nr);

      // Gather Z_RR, lower triangle. The rows of R that fall in one ancestor supernode K are
      // consecutive and share K's row list, so their positions in it are found once per K.
      z_rr.resize(static_cast<std::size_t>(nr) * nr);
      relative.resize(static_cast<std::size_t>(nr));
      for (int a = 0; a < nr;) {
        const int k = pattern.supernode_of(r_rows[a]);
        const int* k_rows = pattern.rows_of(k);
        const int k_nrows = pattern.row_count(k);
        int p = r_rows[a] - pattern.first_column(k);
        for (int b = a; b < nr; ++b) {
          while (p < k_nrows && k_rows[p] < r_rows[b]) ++p;
          if (p == k_nrows || k_rows[p] != r_rows[b])
            throw std::logic_error("selected inverse: factor pattern is not chordal");
          relative[b] = p;
        }
        const int group_end = static_cast<int>(
            std::lower_bound(r_rows + a, r_rows + nr, pattern.first_column(k + 1)) - r_rows);
        for (; a < group_end; ++a) {
          const double* z_col =
              z_values + pattern.value_start(k) +
              static_cast<std::size_t>(r_rows[a] - pattern.first_column(k)) * k_nrows;
          double* out = z_rr.data() + static_cast<std::size_t>(a) * nr;
          for (int b = a; b < nr; ++b) out[b] = z_col[relative[b]];
        }
      }
      dsymm_("L", "L", &nr, &nc, &minus_one, z_rr.data(), &nr, y.data(), &nr, &zero, z_rj, &nrows);
    }
    // Z_JJ = L_JJ^-T L_JJ^-1 - Y' Z_RJ (lower triangle from LAUUM, then the full block).
    dlauum_("L", &nc, inverse.data(), &nc, &info);
    for (int c = 0; c < nc; ++c)
      for (int r = 0; r < c; ++r) inverse[c * nc + r] = inverse[r * nc + c];
    if (nr > 0)
      dgemm_("T", "N", &nc, &nc, &nr, &minus_one, y.data(), &nr, z_rj, &nrows, &one, inverse.data(),
             &nc);
    for (int c = 0; c < nc; ++c)
      for (int r = 0; r < nc; ++r)
        z[c * nrows + r] = 0.5 * (inverse[c * nc + r] + inverse[r * nc + c]);
  }
}

}  // namespace

SelectedInverse::SelectedInverse(std::shared_ptr<const SupernodalLayout> layout,
                                 std::shared_ptr<const double[]> factor_values, BlockSolve solve)
    : layout_(std::move(layout)),
      // Every entry is written below before it is read, so the storage starts uninitialised:
      // zeroing it first was 4 % of a 32 x 32 grid's run.
      z_(std::make_shared_for_overwrite<double[]>(
          static_cast<std::size_t>(layout_->value_count()))),
      l_(std::move(factor_values)),
      solve_(std::move(solve)) {
  advise_huge_pages(z_.get(), static_cast<std::size_t>(layout_->value_count()) * sizeof(double));
  invert_on_pattern(*layout_, l_.get(), z_.get());
}

SelectedInverse SelectedInverse::in_place(std::shared_ptr<const SupernodalLayout> layout,
                                          std::shared_ptr<double[]> values, BlockSolve solve) {
  SelectedInverse out;
  out.layout_ = std::move(layout);
  out.z_ = std::move(values);
  out.solve_ = std::move(solve);
  invert_on_pattern(*out.layout_, out.z_.get(), out.z_.get());
  return out;
}

std::optional<double> SelectedInverse::entry(int i, int j) const {
  if (!layout_) throw std::logic_error("selected inverse without its factor");
  const auto at = layout_->locate(i, j);
  if (!at) {
    // In different trees of the elimination forest, the unknowns are in different connected
    // components of N's graph: N is block diagonal between them, and so is its inverse.
    if (!layout_->connected(i, j)) return 0.0;
    return std::nullopt;
  }
  return z_[layout_->value_index(*at)];
}

bool SelectedInverse::gather(std::span<const int> unknowns, Eigen::MatrixXd& out) const {
  if (!layout_) throw std::logic_error("selected inverse without its factor");
  const SupernodalLayout& pattern = *layout_;
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  out.resize(n, n);
  // (position, index into unknowns), in the factor's order.
  std::vector<std::pair<int, Eigen::Index>> order(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    const int i = unknowns[static_cast<std::size_t>(k)];
    if (i < 0 || i >= size()) throw std::out_of_range("inverse entry outside the matrix");
    order[static_cast<std::size_t>(k)] = {pattern.position(i), k};
  }
  std::sort(order.begin(), order.end());
  for (std::size_t c = 0; c < order.size(); ++c) {
    const auto [b, kb] = order[c];
    const int s = pattern.supernode_of(b);
    const int first = pattern.first_column(s);
    const int* rows = pattern.rows_of(s);
    const int* end = rows + pattern.row_count(s);
    const double* column =
        z_.get() + pattern.value_start(s) +
        static_cast<std::size_t>(b - first) * static_cast<std::size_t>(pattern.row_count(s));
    // The rows asked come in increasing order: each search starts where the last one ended,
    // by doubling steps (the rows of one station or leg lie close together).
    const int* at = rows + (b - first);
    for (std::size_t r = c; r < order.size(); ++r) {
      const auto [a, ka] = order[r];
      std::ptrdiff_t step = 1;
      const int* low = at;
      while (step < end - low && low[step] < a) {
        low += step;
        step *= 2;
      }
      at = std::lower_bound(low, low + std::min(step + 1, end - low), a);
      double value;
      if (at != end && *at == a) {
        value = column[at - rows];
      } else {
        if (layout_->connected(unknowns[static_cast<std::size_t>(ka)],
                               unknowns[static_cast<std::size_t>(kb)]))
          return false;
        value = 0.0;
      }
      out(ka, kb) = value;
      out(kb, ka) = value;
    }
  }
  return true;
}

double SelectedInverse::at(int i, int j) const {
  const auto value = entry(i, j);
  if (!value) throw std::out_of_range("inverse entry outside the pattern of the factor");
  return *value;
}

Eigen::VectorXd SelectedInverse::diagonal() const {
  Eigen::VectorXd d(size());
  for (int i = 0; i < size(); ++i) d[i] = at(i, i);
  return d;
}

Eigen::VectorXd SelectedInverse::column(int j) const {
  const int js[] = {j};
  return columns(js).col(0);
}

Eigen::MatrixXd SelectedInverse::columns(std::span<const int> js) const {
  const int n = size();
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(js.size()));
  for (std::size_t c = 0; c < js.size(); ++c) {
    if (js[c] < 0 || js[c] >= n) throw std::out_of_range("inverse column outside the matrix");
    e(js[c], static_cast<Eigen::Index>(c)) = 1.0;
  }
  return solve(e);
}

namespace {

// A row segment Z_iJ: row i (permuted) by the columns of supernode J.
std::uint64_t segment_key(int row, int supernode) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(row)) << 32) |
         static_cast<std::uint32_t>(supernode);
}

}  // namespace

std::vector<double> SelectedInverse::entries(std::span<const std::pair<int, int>> pairs,
                                             EntriesWork* work) const {
  if (!layout_) throw std::logic_error("selected inverse without its factor");
  const SupernodalLayout& pattern = *layout_;
  const int n = size();
  const bool keeps_factor = static_cast<bool>(l_);
  // Where (a, b), permuted, a > b, lies in z_; -1 off the pattern.
  const auto on_pattern = [&pattern](int a, int b) -> std::ptrdiff_t {
    const int k = pattern.supernode_of(b);
    const int first = pattern.first_column(k);
    const int* begin = pattern.rows_of(k);
    const int* end = begin + pattern.row_count(k);
    const int* it = std::lower_bound(begin + (b - first), end, a);
    if (it == end || *it != a) return -1;
    return static_cast<std::ptrdiff_t>(pattern.value_start(k)) +
           static_cast<std::ptrdiff_t>(b - first) * pattern.row_count(k) + (it - begin);
  };

  // The segments needed, found by walking up from each pair's column: a segment (i, J) needs
  // Z_ir for every r in J's rows below its columns, each on the pattern or in a segment of a
  // later supernode.
  std::unordered_map<std::uint64_t, std::size_t> index;  // segment -> position in `segments`
  std::vector<std::pair<int, int>> segments;             // (row, supernode)
  std::vector<std::pair<int, int>> pending;
  const auto need = [&](int a, int b) {  // a > b, off the pattern
    const int k = pattern.supernode_of(b);
    if (index.emplace(segment_key(a, k), segments.size()).second) {
      segments.emplace_back(a, k);
      pending.emplace_back(a, k);
    }
  };
  std::vector<double> out(pairs.size(), 0.0);
  std::vector<std::ptrdiff_t> where(pairs.size(), -1);  // in z_, when on the pattern
  long off_pattern = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [i, j] = pairs[p];
    if (i < 0 || j < 0 || i >= n || j >= n)
      throw std::out_of_range("inverse entry outside the matrix");
    int a = pattern.position(i), b = pattern.position(j);
    if (a < b) std::swap(a, b);
    where[p] = on_pattern(a, b);
    if (where[p] >= 0 || !pattern.connected(i, j)) continue;
    if (!keeps_factor)
      throw std::logic_error("inverse entries off the pattern after Z overwrote the factor");
    ++off_pattern;
    need(a, b);
  }
  while (!pending.empty()) {
    const auto [a, k] = pending.back();
    pending.pop_back();
    const int nc = pattern.first_column(k + 1) - pattern.first_column(k);
    const int* rows = pattern.rows_of(k);
    for (int t = nc; t < pattern.row_count(k); ++t) {
      const int r = rows[t];
      if (r == a) continue;
      const int hi = std::max(a, r), lo = std::min(a, r);
      if (on_pattern(hi, lo) < 0) need(hi, lo);
    }
  }

  // The segments by supernode, computed from the last to the first: each reads only segments
  // of later supernodes.
  std::vector<std::vector<std::size_t>> by_supernode(
      static_cast<std::size_t>(pattern.supernodes()));
  for (std::size_t s = 0; s < segments.size(); ++s)
    by_supernode[static_cast<std::size_t>(segments[s].second)].push_back(s);
  std::vector<std::size_t> offset(segments.size());
  std::size_t total = 0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    offset[s] = total;
    const int k = segments[s].second;
    total += static_cast<std::size_t>(pattern.first_column(k + 1) - pattern.first_column(k));
  }
  std::vector<double> values(total);
  const auto value = [&](int a, int b) {  // Z_ab, permuted, a > b
    const std::ptrdiff_t at = on_pattern(a, b);
    if (at >= 0) return z_[static_cast<std::size_t>(at)];
    const int k = pattern.supernode_of(b);
    return values[offset[index.at(segment_key(a, k))] +
                  static_cast<std::size_t>(b - pattern.first_column(k))];
  };
  const double one = 1.0, minus_one = -1.0, zero = 0.0;
  std::vector<double> gathered, product;
  for (int k = pattern.supernodes() - 1; k >= 0; --k) {
    const std::vector<std::size_t>& here = by_supernode[static_cast<std::size_t>(k)];
    if (here.empty()) continue;
    const int m = static_cast<int>(here.size());
    const int nc = pattern.first_column(k + 1) - pattern.first_column(k);
    const int nrows = pattern.row_count(k);
    const int nr = nrows - nc;
    const int* rows = pattern.rows_of(k);
    const double* l = l_.get() + pattern.value_start(k);
    product.assign(static_cast<std::size_t>(m) * nc, 0.0);
    if (nr > 0) {
      // G = Z_{rows asked, R} (m x nr), then G L_RJ (m x nc).
      gathered.resize(static_cast<std::size_t>(m) * nr);
      // The rows of R in one ancestor K are consecutive: for a row a after K, all their
      // entries are in row a of K's block, on the pattern or in one segment (a, K).
      for (int t = 0; t < nr;) {
        const int k = pattern.supernode_of(rows[nc + t]);
        const int fk = pattern.first_column(k), lk = pattern.first_column(k + 1);
        int end = t;
        while (end < nr && rows[nc + end] < lk) ++end;
        const int k_nrows = pattern.row_count(k);
        const int* k_rows = pattern.rows_of(k);
        for (int q = 0; q < m; ++q) {
          const int a = segments[here[static_cast<std::size_t>(q)]].first;
          double* g = gathered.data() + q;
          if (a >= lk) {
            const int* it = std::lower_bound(k_rows + (lk - fk), k_rows + k_nrows, a);
            const double* from;
            std::size_t stride;
            if (it != k_rows + k_nrows && *it == a) {
              from = z_.get() + pattern.value_start(k) + (it - k_rows);
              stride = static_cast<std::size_t>(k_nrows);
            } else {
              from = values.data() + offset[index.at(segment_key(a, k))];
              stride = 1;
            }
            for (int u = t; u < end; ++u)
              g[static_cast<std::size_t>(u) * m] =
                  from[static_cast<std::size_t>(rows[nc + u] - fk) * stride];
          } else {
            for (int u = t; u < end; ++u) {
              const int r = rows[nc + u];
              g[static_cast<std::size_t>(u) * m] = value(std::max(a, r), std::min(a, r));
            }
          }
        }
        t = end;
      }
      dgemm_("N", "N", &m, &nc, &nr, &one, gathered.data(), &m, l + nc, &nrows, &zero,
             product.data(), &m);
    }
    // Z_{rows asked, J} = -(G L_RJ) L_JJ^-1.
    dtrsm_("R", "L", "N", "N", &m, &nc, &minus_one, l, &nrows, product.data(), &m);
    for (int q = 0; q < m; ++q) {
      const std::size_t s = here[static_cast<std::size_t>(q)];
      for (int c = 0; c < nc; ++c)
        values[offset[s] + static_cast<std::size_t>(c)] =
            product[static_cast<std::size_t>(c) * m + q];
    }
  }

  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (where[p] >= 0) {
      out[p] = z_[static_cast<std::size_t>(where[p])];
      continue;
    }
    const auto [i, j] = pairs[p];
    if (!pattern.connected(i, j)) continue;
    int a = pattern.position(i), b = pattern.position(j);
    if (a < b) std::swap(a, b);
    out[p] = value(a, b);
  }
  if (work) {
    work->off_pattern = off_pattern;
    work->segments = static_cast<long>(segments.size());
    work->segment_values = static_cast<long>(total);
  }
  return out;
}

Eigen::MatrixXd SelectedInverse::solve(const Eigen::MatrixXd& b) const {
  if (!solve_) throw std::logic_error("selected inverse without its factor");
  if (b.rows() != size()) throw std::invalid_argument("right-hand side of the wrong size");
  return solve_(b);
}

}  // namespace inertc
