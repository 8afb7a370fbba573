#pragma once
/// \file search_report.hpp
/// The allocation search (allocation_search.hpp) in the listing (part of section 11, after the
/// study's schemes if the deck has both); its JSON is json_search.hpp.

#include "inertc/report/listing.hpp"
#include "inertc/study/allocation_search.hpp"

namespace inertc {

/// The search's rows: the finest scheme first, then the ranking (SEARCH: the steps taken,
/// the best last; EXHAUSTIVE: best first), with DF, screened V'PV, the variance of unit weight,
/// BIC, AIC, the F-test against the finest scheme and its verdict, and the rigorous V'PV of the
/// re-adjusted rows; then the best scheme, the criteria's second opinion and the schemes the
/// F-tests cannot tell from the best. Processor time only when `print_times`.
void write_allocation_search(Listing& listing, const AllocationSearch& search, bool print_times);

/// The confidence set of an EXHAUSTIVE search: its rule, size, preferred member, the
/// kParsimonious most parsimonious members with their F-tests and exact V'PV, and the letter
/// table (write_confidence_letters). Part of write_allocation_search.
void write_confidence_set(Listing& listing, const ConfidenceSet& set);
/// The 9 x 6 table of how many members have each letter in each category, with the set's size
/// and preferred member: what the data decide and what they leave open (also on the summary
/// page).
void write_confidence_letters(Listing& listing, const ConfidenceSet& set);

}  // namespace inertc
