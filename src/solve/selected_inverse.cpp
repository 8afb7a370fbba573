#include "selected_inverse.hpp"

#include <algorithm>
#include <stdexcept>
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
}

namespace inertc {

SelectedInverse::SelectedInverse(std::shared_ptr<const SupernodalLayout> layout,
                                 const double* values, BlockSolve solve)
    : layout_(std::move(layout)),
      // Every entry is written below before it is read, so the storage starts uninitialised:
      // zeroing it first was 4 % of a 32 x 32 grid's run.
      z_(std::make_shared_for_overwrite<double[]>(
          static_cast<std::size_t>(layout_->value_count()))),
      solve_(std::move(solve)) {
  advise_huge_pages(z_.get(), static_cast<std::size_t>(layout_->value_count()) * sizeof(double));
  const SupernodalLayout& pattern = *layout_;
  const double one = 1.0, minus_one = -1.0, zero = 0.0;
  std::vector<double> inverse;  // L_JJ^-1, then Z_JJ
  std::vector<double> y;        // Y = L_RJ L_JJ^-1
  std::vector<double> z_rr;     // Z_RR gathered, lower triangle
  std::vector<double> z_rj;     // Z_RJ
  std::vector<int> relative;    // position of each row of R in an ancestor's row list
  for (int j = pattern.supernodes() - 1; j >= 0; --j) {
    const int first = pattern.first_column(j);
    const int nc = pattern.first_column(j + 1) - first;
    const int nrows = pattern.row_count(j);
    const int nr = nrows - nc;
    const int* r_rows = pattern.rows_of(j) + nc;
    const double* l = values + pattern.value_start(j);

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
              z_.get() + pattern.value_start(k) +
              static_cast<std::size_t>(r_rows[a] - pattern.first_column(k)) * k_nrows;
          double* out = z_rr.data() + static_cast<std::size_t>(a) * nr;
          for (int b = a; b < nr; ++b) out[b] = z_col[relative[b]];
        }
      }
      z_rj.resize(static_cast<std::size_t>(nr) * nc);
      dsymm_("L", "L", &nr, &nc, &minus_one, z_rr.data(), &nr, y.data(), &nr, &zero, z_rj.data(),
             &nr);
    }
    // Z_JJ = L_JJ^-T L_JJ^-1 - Y' Z_RJ (lower triangle from LAUUM, then the full block).
    dlauum_("L", &nc, inverse.data(), &nc, &info);
    for (int c = 0; c < nc; ++c)
      for (int r = 0; r < c; ++r) inverse[c * nc + r] = inverse[r * nc + c];
    if (nr > 0)
      dgemm_("T", "N", &nc, &nc, &nr, &minus_one, y.data(), &nr, z_rj.data(), &nr, &one,
             inverse.data(), &nc);
    double* z = z_.get() + pattern.value_start(j);
    for (int c = 0; c < nc; ++c) {
      for (int r = 0; r < nc; ++r)
        z[c * nrows + r] = 0.5 * (inverse[c * nc + r] + inverse[r * nc + c]);
      if (nr > 0) std::copy(z_rj.begin() + c * nr, z_rj.begin() + (c + 1) * nr, z + c * nrows + nc);
    }
  }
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

Eigen::MatrixXd SelectedInverse::solve(const Eigen::MatrixXd& b) const {
  if (!solve_) throw std::logic_error("selected inverse without its factor");
  if (b.rows() != size()) throw std::invalid_argument("right-hand side of the wrong size");
  return solve_(b);
}

}  // namespace inertc
