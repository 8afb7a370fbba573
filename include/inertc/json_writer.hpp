#pragma once
/// \file json_writer.hpp
/// `inertc --json FILE`: the results of a run for scripts, in the shape issue 3 fixes:
/// {"program","version","deck":{...},"adjustments":[{...}]}. Keys keep their insertion order
/// (nlohmann::ordered_json) so that the same deck gives the same file byte for byte; numbers
/// are written with full precision (shortest form that reads back to the same double).
///
/// Units: degrees for latitude and longitude (longitude positive east), metres for
/// elevations, shifts and standard deviations, eq. 3.2 units for system parameters.
/// Standard deviations use the a-priori variance of unit weight (sigma0^2 Q, eq. 3.10).
///
/// Later stages add their members by a function of their own: an adjustment's
/// "ordering" or "length_relative_accuracies" are set on the object adjustment_json()
/// returns, a run's "study" on the object json_document() returns.

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "inertc/adjustment.hpp"
#include "inertc/deck.hpp"

namespace inertc {

using Json = nlohmann::ordered_json;

/// What the deck holds: title, ellipsoid, counts, allocation, options in force.
[[nodiscard]] Json deck_json(const Deck& deck);

/// One adjustment: scheme, convergence, counts, V'PV, variance of unit weight, the
/// chi-square test (null when DF <= 0), iterations, stations, parameters, residuals and
/// the poorly determined unknowns.
[[nodiscard]] Json adjustment_json(const Deck& deck, const AdjustmentResult& result);

/// The whole document for one run: program, version, deck, and the adjustments in the
/// order they were made.
[[nodiscard]] Json json_document(const Deck& deck, std::vector<Json> adjustments);

/// Writes `document` indented by two spaces, with a final newline.
void write_json(std::ostream& out, const Json& document);

}  // namespace inertc
