#include "inertc/solve/refined_solve.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace inertc {

namespace {

// Eigen's preconditioner interface (as its DiagonalPreconditioner): z = E^-1 S0^-1 E^-1 r.
class FactorPreconditioner {
 public:
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  FactorPreconditioner() = default;
  template <typename Matrix>
  explicit FactorPreconditioner(const Matrix&) {}

  void use(const CholeskySolver& factored, Eigen::VectorXd e_inverse) {
    factored_ = &factored;
    e_inverse_ = std::move(e_inverse);
  }
  [[nodiscard]] Eigen::Index rows() const { return e_inverse_.size(); }
  [[nodiscard]] Eigen::Index cols() const { return e_inverse_.size(); }
  template <typename Matrix>
  FactorPreconditioner& analyzePattern(const Matrix&) {
    return *this;
  }
  template <typename Matrix>
  FactorPreconditioner& factorize(const Matrix&) {
    return *this;
  }
  template <typename Matrix>
  FactorPreconditioner& compute(const Matrix&) {
    return *this;
  }
  template <typename Rhs>
  [[nodiscard]] Eigen::VectorXd solve(const Rhs& r) const {
    const Eigen::VectorXd scaled = e_inverse_.cwiseProduct(r);
    return e_inverse_.cwiseProduct(factored_->solve(scaled));
  }
  [[nodiscard]] Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  const CholeskySolver* factored_ = nullptr;
  Eigen::VectorXd e_inverse_;
};

}  // namespace

std::optional<RefinedSolve> refined_solve(const Eigen::SparseMatrix<double>& upper,
                                          const Eigen::VectorXd& b, const CholeskySolver& factored,
                                          const Eigen::VectorXd& scale_now,
                                          const Eigen::VectorXd& scale_factored,
                                          const RefinedSolveLimits& limits) {
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Upper, FactorPreconditioner> cg;
  cg.setTolerance(limits.relative_residual);
  cg.setMaxIterations(limits.steps);
  cg.compute(upper);
  cg.preconditioner().use(factored, scale_factored.cwiseQuotient(scale_now));
  RefinedSolve out;
  out.solution = cg.solve(b);
  out.steps = static_cast<int>(cg.iterations());
  out.relative_residual = cg.error();
  if (cg.info() != Eigen::Success || !out.solution.allFinite()) return std::nullopt;
  return out;
}

}  // namespace inertc
