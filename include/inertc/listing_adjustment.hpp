#pragma once
/// \file listing_adjustment.hpp
/// The listing sections of one adjustment (../shared/listing-style.md): 4 iterations,
/// 5 statistics, 6 adjusted positions, 7 system parameters, 8 residuals, and the sequence
/// that prints sections 3-11 in order. Standard deviations are those of eq. 3.10 with the
/// a-priori variance of unit weight (sigma0^2 Q), like the JSON's.

#include <string_view>

#include "inertc/adjustment.hpp"
#include "inertc/allocation_search.hpp"
#include "inertc/deck.hpp"
#include "inertc/listing.hpp"
#include "inertc/study.hpp"

namespace inertc {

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

/// Sections 3-11 of one adjustment in order: those the deck's options leave out are skipped
/// (skip_unrequested_sections), the others printed; a section that this version of inertc
/// cannot print yet is recorded as skipped, with that reason, in the end section.
/// \param print_times false when the listing must not vary (SOURCE_DATE_EPOCH set): section 3
/// then leaves out the time the reordering took.
/// With `study`, section 11 is the deck's allocation study (write_study); with `search`, the
/// allocation search follows in it (write_allocation_search).
void write_adjustment_sections(Listing& listing, const Deck& deck, const AdjustmentResult& result,
                               bool print_times, const Study* study = nullptr,
                               const AllocationSearch* search = nullptr);

/// Everything before the end for one adjusted deck: sections 1, 2 and 3-11.
void write_adjustment_listing(Listing& listing, const Deck& deck, const AdjustmentResult& result,
                              std::string_view deck_text, bool print_times,
                              const Study* study = nullptr,
                              const AllocationSearch* search = nullptr);

}  // namespace inertc
