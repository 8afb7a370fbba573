#pragma once
/// \file weight_span.hpp
/// The a-priori standard errors of one deck must stay within a span the normal equations can
/// carry: each observation's weight is sigma0^2 / sd^2 (thesis eq. 3.7), and weights twelve
/// orders of magnitude apart leave a Cholesky factor in double precision with about four
/// significant digits, so that a loosely held station, or a tightly held one beside loose
/// readings, looks like "not determined by the observations" when it is only lost in rounding.

#include "inertc/deck/card.hpp"
#include "inertc/deck/deck.hpp"

namespace inertc {

/// The largest ratio allowed between two a-priori standard errors of coordinates in one deck
/// (SDLAT, SDLON, SDHGT, the `*FX*` standard errors and their 1 mm default): 1e6, weights
/// 1e12 apart.
inline constexpr double kMaxStandardErrorSpan = 1e6;

/// Adds a diagnostic, on the `*FX*` card whose standard error lies farthest outside the span,
/// when the deck's standard errors span more than kMaxStandardErrorSpan.
void check_standard_error_span(const Deck& deck, Diagnostics& diags);

}  // namespace inertc
