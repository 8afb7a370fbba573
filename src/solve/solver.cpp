#include "inertc/solve/solver.hpp"

#include <cholmod.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>

#include "inertc/solve/supernodal_layout.hpp"
#include "selected_inverse.hpp"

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

void check(const cholmod_common& common, const char* what) {
  if (common.status < CHOLMOD_OK)
    throw std::runtime_error(std::string("CHOLMOD ") + what + " failed, status " +
                             std::to_string(common.status));
}

}  // namespace

// The CHOLMOD handles are members of CholeskySolver::Impl, a class of the library's, so they are
// not in the anonymous namespace: a unity build, where this file is not the main source, would
// otherwise give those members types of internal linkage (GCC's -Wsubobject-linkage).
namespace cholmod_handles {

// One CHOLMOD workspace, started and finished with its owner.
struct Common {
  cholmod_common c{};
  Common() {
    cholmod_start(&c);
    c.print = 0;  // no messages on stdout: the listing is ours
    c.supernodal = CHOLMOD_SUPERNODAL;
  }
  ~Common() { cholmod_finish(&c); }
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
};

// A factor, shared between the solver and the selected inverses made from it: they solve with
// it after the solver has moved on, so the solver never overwrites a shared one.
struct Factor {
  Common common;
  cholmod_factor* f = nullptr;
  ~Factor() {
    if (f) cholmod_free_factor(&f, &common.c);
  }
};

}  // namespace cholmod_handles

using cholmod_handles::Common;
using cholmod_handles::Factor;

namespace {

// CHOLMOD's supernodal factor seen as supernodal_layout.hpp's view (values null before the
// numeric factorisation).
SupernodalFactor view_of(const cholmod_factor& f) {
  if (!f.is_super) throw std::logic_error("CHOLMOD returned a simplicial analysis");
  SupernodalFactor view;
  view.size = static_cast<int>(f.n);
  view.supernodes = static_cast<int>(f.nsuper);
  view.super = static_cast<const int*>(f.super);
  view.row_starts = static_cast<const int*>(f.pi);
  view.value_starts = static_cast<const int*>(f.px);
  view.rows = static_cast<const int*>(f.s);
  view.values = static_cast<const double*>(f.x);
  return view;
}

std::shared_ptr<const SupernodalLayout> layout_of(const cholmod_factor& f) {
  const int* perm = static_cast<const int*>(f.Perm);
  return std::make_shared<const SupernodalLayout>(view_of(f), Permutation(perm, perm + f.n));
}

// The diagonal entry L_kk of a supernodal factor, k in the permuted order.
double factor_diagonal(const cholmod_factor& f, const SupernodalLayout& layout, int k) {
  const int s = layout.supernode_of(k);
  const int c = k - layout.first_column(s);
  return static_cast<const double*>(f.x)[layout.value_index({s, c, c})];
}

// How eagerly the analysis merges supernodes. Each supernode costs an OpenMP region (whose end
// is a futex wake even on one thread) and a workspace besides its BLAS calls, which on a small
// matrix is most of the factorisation: with 8/32/128 columns and 0.8/0.3/0.1 of explicit zeros,
// one adjustment of data/arizona.dat (270 unknowns) took 4.8 ms instead of 5.5. On a large one
// the explicit zeros cost memory and operations instead (a 32 x 32 AAA grid stored 16 % more),
// so beyond kSmallSystem unknowns CHOLMOD's defaults (4/16/48, 0.8/0.1/0.05) stay.
constexpr std::size_t kSmallSystem = 2000;

void amalgamate(cholmod_common& c, std::size_t unknowns) {
  const bool small = unknowns < kSmallSystem;
  c.nrelax[0] = small ? 8 : 4;
  c.nrelax[1] = small ? 32 : 16;
  c.nrelax[2] = small ? 128 : 48;
  c.zrelax[0] = 0.8;
  c.zrelax[1] = small ? 0.3 : 0.1;
  c.zrelax[2] = small ? 0.1 : 0.05;
}

}  // namespace

void use_one_solver_thread() {
#ifdef _OPENMP
  omp_set_num_threads(1);
  omp_set_max_active_levels(0);
#endif
}

OneSolverThread::OneSolverThread() {
#ifdef _OPENMP
  threads_ = omp_get_max_threads();
  active_levels_ = omp_get_max_active_levels();
#endif
  use_one_solver_thread();
}

OneSolverThread::~OneSolverThread() {
#ifdef _OPENMP
  omp_set_num_threads(threads_);
  omp_set_max_active_levels(active_levels_);
#endif
}

void advise_huge_pages(void* p, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (!p || bytes < 2 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

namespace {

void* huge_malloc(std::size_t bytes) {
  void* p = std::malloc(bytes);
  advise_huge_pages(p, bytes);
  return p;
}

void* huge_calloc(std::size_t count, std::size_t size) {
  void* p = std::calloc(count, size);
  advise_huge_pages(p, count * size);
  return p;
}

void* huge_realloc(void* old, std::size_t bytes) {
  void* p = std::realloc(old, bytes);
  advise_huge_pages(p, bytes);
  return p;
}

}  // namespace

void use_huge_pages() {
  SuiteSparse_config.malloc_func = huge_malloc;
  SuiteSparse_config.calloc_func = huge_calloc;
  SuiteSparse_config.realloc_func = huge_realloc;
  SuiteSparse_config.free_func = std::free;
}

namespace {

// A factor of the same pattern (and, until factorised, values) as `factor`, for a factorisation
// that must not overwrite one a selected inverse still holds.
std::shared_ptr<Factor> copy_of(const Factor& factor) {
  auto fresh = std::make_shared<Factor>();
  fresh->f = cholmod_copy_factor(factor.f, &fresh->common.c);
  check(fresh->common.c, "copy_factor");
  return fresh;
}

}  // namespace

struct CholeskySolver::Impl {
  Common common;  // analyses and factorisations
  std::shared_ptr<Factor> factor;
  // The factor's pattern, from its analysis; shared with the selected inverses made from it.
  std::shared_ptr<const SupernodalLayout> layout;
  Eigen::VectorXd diagonal;  // the factorised matrix's diagonal, original order
  std::vector<FactorCost> costs;
  std::optional<int> failed;
  bool factored = false;
  int analyses = 0;
  int factorisations = 0;

  cholmod_factor* analyse_one(cholmod_sparse& a, const Candidate& candidate) {
    common.c.nmethods = 1;
    amalgamate(common.c, a.ncol);
    cholmod_factor* f = nullptr;
    if (candidate.permutation) {
      if (candidate.permutation->size() != a.ncol)
        throw std::logic_error("permutation of the wrong size");
      common.c.method[0].ordering = CHOLMOD_GIVEN;
      common.c.postorder = 0;
      f = cholmod_analyze_p(&a, const_cast<int*>(candidate.permutation->data()), nullptr, 0,
                            &common.c);
    } else {
      common.c.method[0].ordering =
          candidate.fallback == CholmodOrdering::Metis ? CHOLMOD_METIS : CHOLMOD_AMD;
      common.c.postorder = 1;
      f = cholmod_analyze(&a, &common.c);
    }
    check(common.c, "analyse");
    costs.push_back({common.c.lnz, common.c.fl});
    return f;
  }

  void keep(cholmod_factor* f) {
    factor = std::make_shared<Factor>();
    factor->f = f;  // CHOLMOD's default allocators: any common frees it
    layout = layout_of(*f);
    factored = false;
    failed.reset();
    ++analyses;
  }
};

CholeskySolver::CholeskySolver() : impl_(std::make_unique<Impl>()) {}
CholeskySolver::~CholeskySolver() = default;
CholeskySolver::CholeskySolver(CholeskySolver&&) noexcept = default;
CholeskySolver& CholeskySolver::operator=(CholeskySolver&&) noexcept = default;

void CholeskySolver::analyse(const Eigen::SparseMatrix<double>& upper,
                             const std::optional<Permutation>& permutation,
                             CholmodOrdering fallback) {
  analyse_cheapest(upper, {Candidate{permutation, fallback}});
}

std::size_t CholeskySolver::analyse_cheapest(const Eigen::SparseMatrix<double>& upper,
                                             const std::vector<Candidate>& candidates) {
  Impl& s = *impl_;
  if (candidates.empty()) throw std::logic_error("no ordering to analyse");
  cholmod_sparse a = view_of(upper);
  s.costs.clear();
  if (candidates.size() == 1) {
    s.keep(s.analyse_one(a, candidates.front()));
    return 0;
  }
  // The candidates are compared by a simplicial analysis: the column counts give the factor's
  // non-zeros and operations in time linear in N's non-zeros, without building the supernodal
  // pattern of an ordering that is not taken (a profile ordering of a large network can have a
  // hundred times the fill). The winner's permutation is then analysed supernodally as given.
  s.common.c.supernodal = CHOLMOD_SIMPLICIAL;
  std::size_t chosen = 0;
  Permutation best;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    cholmod_factor* f = s.analyse_one(a, candidates[c]);
    const FactorCost& cost = s.costs.back();
    const FactorCost& best_cost = s.costs[chosen];
    if (c == 0 || cost.flops < best_cost.flops ||
        (cost.flops == best_cost.flops && cost.nonzeros < best_cost.nonzeros)) {
      const int* perm = static_cast<const int*>(f->Perm);
      best.assign(perm, perm + f->n);
      chosen = c;
    }
    cholmod_free_factor(&f, &s.common.c);
  }
  s.common.c.supernodal = CHOLMOD_SUPERNODAL;
  const std::vector<FactorCost> costs = s.costs;
  s.keep(s.analyse_one(a, Candidate{best, CholmodOrdering::Amd}));
  s.costs = costs;
  return chosen;
}

const std::vector<FactorCost>& CholeskySolver::costs() const {
  return impl_->costs;
}

bool CholeskySolver::factorise(const Eigen::SparseMatrix<double>& upper) {
  Impl& s = *impl_;
  if (!s.factor) throw std::logic_error("factorise before analyse");
  if (s.factor.use_count() > 1)  // a selected inverse still solves with this one
    s.factor = copy_of(*s.factor);
  cholmod_sparse a = view_of(upper);
  cholmod_factorize(&a, s.factor->f, &s.common.c);
  ++s.factorisations;
  s.failed.reset();
  s.factored = false;
  if (s.common.c.status == CHOLMOD_NOT_POSDEF) {
    const int* perm = static_cast<const int*>(s.factor->f->Perm);
    s.failed = perm[s.factor->f->minor];
    return false;
  }
  check(s.common.c, "factorize");
  // The numeric factorisation's workspace (room for its largest update matrix, among others)
  // serves neither
  // the solves, which have a workspace each, nor the selected inverse, whose peak it would
  // otherwise add to (100 x 100 grid: 18 MB of the run's peak); the next factorisation makes it
  // again.
  cholmod_free_work(&s.common.c);
  const cholmod_factor& f = *s.factor->f;
  if (!f.is_super) throw std::logic_error("CHOLMOD returned a simplicial factor");
  s.diagonal = upper.diagonal();
  s.factored = true;
  return true;
}

std::optional<int> CholeskySolver::failed_unknown() const {
  return impl_->failed;
}

namespace {

Eigen::MatrixXd solve_with(const Factor& factor, const Eigen::MatrixXd& b) {
  Common common;  // a workspace of its own: solves from several threads do not share one
  cholmod_dense rhs{};
  rhs.nrow = static_cast<std::size_t>(b.rows());
  rhs.ncol = static_cast<std::size_t>(b.cols());
  rhs.nzmax = rhs.nrow * rhs.ncol;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor.f, &rhs, &common.c);
  check(common.c, "solve");
  Eigen::MatrixXd out =
      Eigen::Map<const Eigen::MatrixXd>(static_cast<double*>(x->x), b.rows(), b.cols());
  cholmod_free_dense(&x, &common.c);
  return out;
}

}  // namespace

Eigen::VectorXd CholeskySolver::solve(const Eigen::VectorXd& b) const {
  const Impl& s = *impl_;
  if (!s.factored) throw std::logic_error("solve without a factorisation");
  return solve_with(*s.factor, b);
}

Eigen::MatrixXd CholeskySolver::solve_columns(const Eigen::MatrixXd& b) const {
  const Impl& s = *impl_;
  if (!s.factored) throw std::logic_error("solve without a factorisation");
  return solve_with(*s.factor, b);
}

Eigen::VectorXd CholeskySolver::pivot_ratios() const {
  const Impl& s = *impl_;
  if (!s.factored) throw std::logic_error("pivot ratios without a factorisation");
  const Permutation perm = permutation();
  Eigen::VectorXd ratios(static_cast<Eigen::Index>(perm.size()));
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const double lkk = factor_diagonal(*s.factor->f, *s.layout, static_cast<int>(k));
    ratios[perm[k]] = lkk * lkk / s.diagonal[perm[k]];
  }
  return ratios;
}

SelectedInverse CholeskySolver::selected_inverse() const {
  const Impl& s = *impl_;
  if (!s.factored) throw std::logic_error("inverse without a factorisation");
  std::shared_ptr<const Factor> keep = s.factor;
  // The values share the factor's lifetime, as the solves do.
  std::shared_ptr<const double[]> values(keep, static_cast<const double*>(s.factor->f->x));
  return SelectedInverse(s.layout, std::move(values),
                         [keep](const Eigen::MatrixXd& b) { return solve_with(*keep, b); });
}

namespace {

// The factor a selected inverse made in place solves with: made again from its pattern, once,
// by the first solve asked for (from any thread: the snooping's update asks one at a time, but
// nothing here relies on it).
class FactorAgain {
 public:
  FactorAgain(std::shared_ptr<const Factor> pattern, const Eigen::SparseMatrix<double>& upper)
      : pattern_(std::move(pattern)), upper_(upper) {}
  const Factor& factor() {
    std::call_once(once_, [this] {
      std::shared_ptr<Factor> fresh = copy_of(*pattern_);
      cholmod_sparse a = view_of(upper_);
      cholmod_factorize(&a, fresh->f, &fresh->common.c);
      check(fresh->common.c, "factorize");
      if (fresh->common.c.status == CHOLMOD_NOT_POSDEF)
        throw std::logic_error("the factor made again for a solve is not the first");
      cholmod_free_work(&fresh->common.c);
      factor_ = std::move(fresh);
      Eigen::SparseMatrix<double>().swap(upper_);
    });
    return *factor_;
  }

 private:
  std::shared_ptr<const Factor> pattern_;  // its values are the selected inverse's now
  Eigen::SparseMatrix<double> upper_;
  std::once_flag once_;
  std::shared_ptr<Factor> factor_;
};

}  // namespace

SelectedInverse CholeskySolver::take_selected_inverse(const Eigen::SparseMatrix<double>& upper) {
  Impl& s = *impl_;
  if (!s.factored) throw std::logic_error("inverse without a factorisation");
  if (s.factor.use_count() > 1)
    throw std::logic_error("the factor is shared: its selected inverse cannot overwrite it");
  // The solver keeps the pattern (permutation(), factor_nonzeros()); its next factorise() works
  // on a copy, as after selected_inverse(), and it solves nothing until then.
  std::shared_ptr<Factor> taken = s.factor;
  s.factored = false;
  std::shared_ptr<double[]> values(taken, static_cast<double*>(taken->f->x));
  auto again = std::make_shared<FactorAgain>(taken, upper);
  return SelectedInverse::in_place(s.layout, std::move(values), [again](const Eigen::MatrixXd& b) {
    return solve_with(again->factor(), b);
  });
}

Permutation CholeskySolver::permutation() const {
  const Impl& s = *impl_;
  if (!s.factor) throw std::logic_error("no analysis");
  const int* perm = static_cast<const int*>(s.factor->f->Perm);
  return Permutation(perm, perm + s.factor->f->n);
}

long CholeskySolver::factor_nonzeros() const {
  const Impl& s = *impl_;
  if (!s.factor || !s.factor->f->is_super) return 0;
  // The supernodes' lower trapezoids, explicit zeros included: what the factor stores.
  const cholmod_factor& f = *s.factor->f;
  const int* super = static_cast<const int*>(f.super);
  const int* pi = static_cast<const int*>(f.pi);
  long count = 0;
  for (std::size_t k = 0; k < f.nsuper; ++k) {
    const long nc = super[k + 1] - super[k];
    const long nrows = pi[k + 1] - pi[k];
    count += nc * nrows - nc * (nc - 1) / 2;
  }
  return count;
}

int CholeskySolver::analyses() const {
  return impl_->analyses;
}
int CholeskySolver::factorisations() const {
  return impl_->factorisations;
}

Eigen::SparseMatrix<double> with_cliques(const Eigen::SparseMatrix<double>& upper,
                                         const std::vector<std::vector<int>>& cliques) {
  const int n = static_cast<int>(upper.cols());
  // The connected components of N's graph, by union-find with path halving.
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](int k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (int c = 0; c < n; ++c)
    for (int p = upper.outerIndexPtr()[c]; p < upper.outerIndexPtr()[c + 1]; ++p)
      parent[root(upper.innerIndexPtr()[p])] = root(c);
  for (int k = 0; k < n; ++k) parent[k] = root(k);  // each unknown's component, flat
  // The cliques each unknown is in (compressed), so that each column is built once, with a
  // mark per row: the cliques overlap a great deal (a reading's with its neighbours', and with
  // N's own pairs), and sorting every duplicate cost more than the analysis of small decks.
  std::vector<int> member_start(static_cast<std::size_t>(n) + 1, 0);
  for (const std::vector<int>& clique : cliques)
    for (int k : clique) ++member_start[k + 1];
  std::partial_sum(member_start.begin(), member_start.end(), member_start.begin());
  std::vector<int> members(static_cast<std::size_t>(member_start[n]));
  {
    std::vector<int> next(member_start.begin(), member_start.end() - 1);
    for (std::size_t q = 0; q < cliques.size(); ++q)
      for (int k : cliques[q]) members[next[k]++] = static_cast<int>(q);
  }
  Eigen::SparseMatrix<double> out(n, n);
  std::vector<int> starts{0}, indices;
  std::vector<double> values;
  indices.reserve(static_cast<std::size_t>(upper.nonZeros()));
  values.reserve(static_cast<std::size_t>(upper.nonZeros()));
  std::vector<int> mark(static_cast<std::size_t>(n), -1);
  std::vector<int> added;
  for (int c = 0; c < n; ++c) {
    const int begin = upper.outerIndexPtr()[c], end = upper.outerIndexPtr()[c + 1];
    for (int p = begin; p < end; ++p) mark[upper.innerIndexPtr()[p]] = c;
    added.clear();
    for (int m = member_start[c]; m < member_start[c + 1]; ++m)
      for (int r : cliques[members[m]])
        if (r < c && mark[r] != c && parent[r] == parent[c]) {
          mark[r] = c;
          added.push_back(r);
        }
    std::sort(added.begin(), added.end());
    // Merge N's column (sorted) with the added rows, none of which it holds.
    int p = begin;
    auto a = added.begin();
    while (p < end || a != added.end()) {
      if (a == added.end() || (p < end && upper.innerIndexPtr()[p] < *a)) {
        indices.push_back(upper.innerIndexPtr()[p]);
        values.push_back(upper.valuePtr()[p]);
        ++p;
      } else {
        indices.push_back(*a++);
        values.push_back(0.0);
      }
    }
    starts.push_back(static_cast<int>(indices.size()));
  }
  out.resizeNonZeros(static_cast<Eigen::Index>(indices.size()));
  std::copy(starts.begin(), starts.end(), out.outerIndexPtr());
  std::copy(indices.begin(), indices.end(), out.innerIndexPtr());
  std::copy(values.begin(), values.end(), out.valuePtr());
  return out;
}

}  // namespace inertc
