#pragma once
/// \file listing_study.hpp
/// Listing section 11, the allocation study (docs/LISTING.md; thesis Appendices 1-3, Table 3).

#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct Study;  // study.hpp

/// Section 11: one line per scheme in the manner of Appendix 1 (failed schemes with the
/// reason), the F-test tables of Appendices 2 and 3, the ranking of Table 3 and the preferred
/// allocation with its reasons. `deck` names the stations of the ranking's lines; without one
/// (a table of prior results) the columns the table lacks are left out.
void write_study(Listing& listing, const Study& study, const Deck* deck);

}  // namespace inertc
