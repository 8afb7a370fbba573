#pragma once
/// \file error_ellipse.hpp
/// Error ellipses of a horizontal position: the semi-axes are the square roots of the eigenvalues
/// of the 2x2 north/east covariance, the semi-major axis points along the eigenvector of the larger
/// eigenvalue. The confidence ellipse of probability p scales the standard (1 sigma) ellipse by
/// sqrt(chi-square quantile(p) with 2 degrees of freedom), 2.4477 for 95 %; a confidence
/// interval of a single coordinate (the vertical) by the normal quantile (1 + p) / 2, 1.9600
/// for 95 %. Both assume the variance of unit weight is known (the a-priori one); with the
/// a-posteriori one of `df` degrees of freedom the factors come from Student's t and
/// Fisher's F instead. Pure functions; bad arguments throw std::invalid_argument.

namespace inertc {

/// An ellipse of a horizontal position, in metres and radians.
struct ErrorEllipse {
  double semi_major = 0.0;  ///< metres, >= semi_minor
  double semi_minor = 0.0;  ///< metres, >= 0
  /// Azimuth of the semi-major axis, clockwise from north, in [0, pi) radians. A circle
  /// (equal eigenvalues) has azimuth 0.
  double azimuth = 0.0;

  /// The azimuth in degrees, in [0, 180).
  [[nodiscard]] double azimuth_degrees() const;
  /// The same ellipse with both semi-axes multiplied by `factor` (e.g. ellipse_scale(0.95)).
  [[nodiscard]] ErrorEllipse scaled(double factor) const;
};

/// The standard (1 sigma) ellipse of the covariance [[c_nn, c_ne], [c_ne, c_ee]] (m^2, north
/// first). The matrix must be finite and positive semi-definite (a negative determinant within
/// rounding of the larger eigenvalue counts as zero).
[[nodiscard]] ErrorEllipse error_ellipse(double c_nn, double c_ne, double c_ee);

/// Factor from the standard ellipse to the confidence ellipse of probability 0 < p < 1 with a
/// known variance of unit weight: sqrt(chi-square quantile(p), 2 degrees of freedom).
[[nodiscard]] double ellipse_scale(double probability);
/// The same with the a-posteriori variance of unit weight of `df` > 0 degrees of freedom:
/// sqrt(2 F quantile(p), (2, df) degrees of freedom).
[[nodiscard]] double ellipse_scale(double probability, int df);

/// Factor from a standard deviation to the half-width of the two-sided confidence interval of
/// probability 0 < p < 1 with a known variance of unit weight: the normal quantile (1 + p) / 2.
[[nodiscard]] double interval_scale(double probability);
/// The same with the a-posteriori variance of `df` > 0 degrees of freedom: Student's t.
[[nodiscard]] double interval_scale(double probability, int df);

}  // namespace inertc
