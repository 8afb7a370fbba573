#pragma once
/// \file listing_ordering.hpp
/// Listing section 3, REORDERING (docs/LISTING.md): what the reordering of the unknowns did to
/// the normal matrix.

#include <cstdint>
#include <string>

#include "inertc/report/listing.hpp"

namespace inertc {

struct OrderingReport;  // ordering_report.hpp

/// Writes section 3. \param print_time false when the listing must not vary between runs
/// (SOURCE_DATE_EPOCH set, RunTime::reproducible): the time is then left out and the line
/// says so.
void write_ordering(Listing& listing, const OrderingReport& report, bool print_time);

/// The reduction of a profile or half-bandwidth from `before` to `after` as section 3 prints it:
/// the per cent to one decimal, right-aligned in 10 columns ("    77.9 %"); empty when `before`
/// is not positive. The HTML page shows the same words.
[[nodiscard]] std::string ordering_reduction(std::int64_t before, std::int64_t after);

}  // namespace inertc
