#pragma once
/// \file left_out_readings.hpp
/// The test of a reading that an adjustment left out. A wrong station number on a `*MK*` card
/// moves a reading kilometres from where the leg puts it, far outside eq. 3.2's linear range:
/// the adjustment with it does not converge, so it has no T_q of its own (reading_tests.hpp).
/// Left out, the others converge; the reading is then tested back in: its q = 3 test is the
/// generalised likelihood ratio test of the deck *with* it, in that deck's model linearised at
/// the solution without it. That is one Gauss-Newton step from a converged point, with the
/// reading's misclosures at that point (L_b - F(X^), its two differences); its statistic is
/// the same T_q = e^'P C M^-1 C'P e^ / sigma0^2 with e^ the step's linear residuals and M from
/// the cofactors of that step. For a blunder small enough for the adjustment with it to
/// converge, the statistic agrees with the one the snooping computes there (the tests compare
/// the two); for a wrong station number it is the measure of how far the reading is from
/// where the rest of the survey puts it.
///
/// Each reading is tested in the deck with it and without the other readings left out, so that
/// their blunders do not enter its test: one factorisation of N per reading tested.
///
/// Units: as reading_tests.hpp (blunders and MDBs in metres north, east, up).

#include <vector>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/quality/testing_theory.hpp"

namespace inertc {

/// The test of the reading `ref` of `deck`, linearised at `solution` (the values of an
/// adjustment of `deck` without that reading: its unknowns, which are `deck`'s, since leaving a
/// reading out leaves every station and parameter), at `levels`. `ref`, `line` and the other
/// identifying members of the result are of `deck`. Throws std::invalid_argument when
/// `solution` has not one value per unknown of `deck` or `ref` is no reading that enters a
/// difference.
[[nodiscard]] ReadingTest test_left_out_reading(const Deck& deck, ReadingRef ref,
                                                const Eigen::VectorXd& solution,
                                                const BMethodLevels& levels);

/// The readings of `deck` on the deck lines `lines`, in the order of the lines given; a line
/// that is no reading is skipped, and so is a line 0 (the readings of a deck made in memory,
/// which have no lines).
[[nodiscard]] std::vector<ReadingRef> readings_on_lines(const Deck& deck,
                                                        const std::vector<int>& lines);

}  // namespace inertc
