#include "inertc/solver.hpp"

#include <cholmod.h>

#include <stdexcept>
#include <string>

namespace inertc {

namespace {

// A non-owning CHOLMOD view of an Eigen upper-triangular compressed matrix.
cholmod_sparse view_of(const Eigen::SparseMatrix<double>& upper) {
  if (!upper.isCompressed()) throw std::logic_error("normal matrix must be compressed");
  cholmod_sparse a{};
  a.nrow = static_cast<std::size_t>(upper.rows());
  a.ncol = static_cast<std::size_t>(upper.cols());
  a.nzmax = static_cast<std::size_t>(upper.nonZeros());
  a.p = const_cast<int*>(upper.outerIndexPtr());
  a.i = const_cast<int*>(upper.innerIndexPtr());
  a.x = const_cast<double*>(upper.valuePtr());
  a.stype = 1;
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  return a;
}

}  // namespace

struct CholeskySolver::Impl {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  Eigen::SparseMatrix<double> lower;  // simplicial copy of the last factor
  Eigen::VectorXd diagonal;           // the factorised matrix's diagonal, original order
  std::optional<int> failed;
  int analyses = 0;
  int factorisations = 0;

  Impl() {
    cholmod_start(&common);
    common.print = 0;  // no messages on stdout: the listing is ours
    common.supernodal = CHOLMOD_SUPERNODAL;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  void check(const char* what) const {
    if (common.status < CHOLMOD_OK)
      throw std::runtime_error(std::string("CHOLMOD ") + what + " failed, status " +
                               std::to_string(common.status));
  }
  Eigen::SparseMatrix<double> to_lower();
};

// CHOLMOD turns the factor it converts into a symbolic one, so convert a copy.
Eigen::SparseMatrix<double> CholeskySolver::Impl::to_lower() {
  cholmod_factor* copy = cholmod_copy_factor(factor, &common);
  check("copy_factor");
  cholmod_sparse* l = cholmod_factor_to_sparse(copy, &common);
  cholmod_free_factor(&copy, &common);
  check("factor_to_sparse");
  const int n = static_cast<int>(l->ncol);
  const int* p = static_cast<const int*>(l->p);
  const int nnz = p[n];
  Eigen::SparseMatrix<double> out(n, n);
  out.resizeNonZeros(nnz);
  std::copy(p, p + n + 1, out.outerIndexPtr());
  std::copy(static_cast<const int*>(l->i), static_cast<const int*>(l->i) + nnz,
            out.innerIndexPtr());
  std::copy(static_cast<const double*>(l->x), static_cast<const double*>(l->x) + nnz,
            out.valuePtr());
  cholmod_free_sparse(&l, &common);
  return out;
}

CholeskySolver::CholeskySolver() : impl_(std::make_unique<Impl>()) {}
CholeskySolver::~CholeskySolver() = default;
CholeskySolver::CholeskySolver(CholeskySolver&&) noexcept = default;
CholeskySolver& CholeskySolver::operator=(CholeskySolver&&) noexcept = default;

void CholeskySolver::analyse(const Eigen::SparseMatrix<double>& upper,
                             const std::optional<Permutation>& permutation,
                             CholmodOrdering fallback) {
  Impl& s = *impl_;
  if (s.factor) cholmod_free_factor(&s.factor, &s.common);
  cholmod_sparse a = view_of(upper);
  s.common.nmethods = 1;
  if (permutation) {
    if (permutation->size() != a.ncol) throw std::logic_error("permutation of the wrong size");
    s.common.method[0].ordering = CHOLMOD_GIVEN;
    s.common.postorder = 0;
    s.factor = cholmod_analyze_p(&a, const_cast<int*>(permutation->data()), nullptr, 0, &s.common);
  } else {
    s.common.method[0].ordering = fallback == CholmodOrdering::Metis ? CHOLMOD_METIS : CHOLMOD_AMD;
    s.common.postorder = 1;
    s.factor = cholmod_analyze(&a, &s.common);
  }
  s.check("analyse");
  ++s.analyses;
}

bool CholeskySolver::factorise(const Eigen::SparseMatrix<double>& upper) {
  Impl& s = *impl_;
  if (!s.factor) throw std::logic_error("factorise before analyse");
  cholmod_sparse a = view_of(upper);
  cholmod_factorize(&a, s.factor, &s.common);
  ++s.factorisations;
  s.failed.reset();
  if (s.common.status == CHOLMOD_NOT_POSDEF) {
    const int* perm = static_cast<const int*>(s.factor->Perm);
    s.failed = perm[s.factor->minor];
    s.lower = {};  // nothing of an earlier factorisation may be mistaken for this one's
    return false;
  }
  s.check("factorize");
  s.diagonal = upper.diagonal();
  s.lower = s.to_lower();
  return true;
}

std::optional<int> CholeskySolver::failed_unknown() const {
  return impl_->failed;
}

Eigen::VectorXd CholeskySolver::solve(const Eigen::VectorXd& b) const {
  Impl& s = *impl_;
  if (!s.factor || s.failed) throw std::logic_error("solve without a factorisation");
  cholmod_dense rhs{};
  rhs.nrow = static_cast<std::size_t>(b.size());
  rhs.ncol = 1;
  rhs.nzmax = rhs.nrow;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, s.factor, &rhs, &s.common);
  s.check("solve");
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(x->x), b.size());
  cholmod_free_dense(&x, &s.common);
  return out;
}

Eigen::VectorXd CholeskySolver::pivot_ratios() const {
  const Impl& s = *impl_;
  if (s.failed) throw std::logic_error("pivot ratios of a failed factorisation");
  const Permutation perm = permutation();
  Eigen::VectorXd ratios(static_cast<Eigen::Index>(perm.size()));
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const double lkk = s.lower.valuePtr()[s.lower.outerIndexPtr()[k]];
    ratios[perm[k]] = lkk * lkk / s.diagonal[perm[k]];
  }
  return ratios;
}

SelectedInverse CholeskySolver::selected_inverse() const {
  if (impl_->failed) throw std::logic_error("inverse of a failed factorisation");
  return SelectedInverse(impl_->lower, permutation());
}

Permutation CholeskySolver::permutation() const {
  const Impl& s = *impl_;
  if (!s.factor) throw std::logic_error("no analysis");
  const int* perm = static_cast<const int*>(s.factor->Perm);
  return Permutation(perm, perm + s.factor->n);
}

long CholeskySolver::factor_nonzeros() const {
  return impl_->lower.nonZeros();
}

int CholeskySolver::analyses() const {
  return impl_->analyses;
}
int CholeskySolver::factorisations() const {
  return impl_->factorisations;
}

}  // namespace inertc
