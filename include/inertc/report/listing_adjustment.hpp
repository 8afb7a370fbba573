#pragma once
/// \file listing_adjustment.hpp
/// The listing sections of one adjustment (docs/LISTING.md): 4 iterations, 5 statistics,
/// 6 adjusted positions, 7 system parameters, 8 residuals, and write_listing(), which prints
/// sections 1-11 of a run in order from its results (run_results.hpp). Standard deviations are
/// those of eq. 3.10 with the a-priori variance of unit weight (sigma0^2 Q), like the JSON's.

#include <string_view>

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct AdjustmentResult;  // adjustment.hpp
struct RunResults;        // run_results.hpp

/// Section 4: one line per Gauss-Newton iteration (thesis §3.2), then ADJUSTMENT CONVERGED or
/// why not.
void write_iterations(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// Section 5: observation and unknown counts, DF, V'PV, variance of unit weight (eq. 3.9), the
/// chi-square test (§3.3.4) and the poorly determined unknowns.
void write_statistics(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// Section 6: adjusted positions, shifts from the preliminary ones, standard deviations.
void write_adjusted_positions(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// Section 7: the system parameters of eq. 3.2 with value / sd and the legs that use them.
void write_system_parameters(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// Section 8: residuals V = C - O (eq. 3.8) with their sd, V/SDV and redundancy numbers, and
/// the largest |V/SDV| again.
void write_residuals(Listing& listing, const Deck& deck, const AdjustmentResult& result);

/// What the listing of a run shows besides its results.
struct ListingOptions {
  std::string_view deck_text;  ///< the cards, for PRINT=ECHO in section 1
  /// false when the listing must not vary (SOURCE_DATE_EPOCH set): section 3 then leaves out
  /// the time the reordering took.
  bool print_times = true;
};

/// Sections 1-11 of a run, in order, from its results: each section is printed, or recorded
/// as left out with the reason (the results' own reason for one they did not compute, "not
/// asked for" for one PRINT= leaves out), which the end (write_end) lists. The section table
/// in listing_adjustment.cpp says which is which; a new section joins the listing there.
void write_listing(Listing& listing, const Deck& deck, const RunResults& results,
                   const ListingOptions& options);

}  // namespace inertc
