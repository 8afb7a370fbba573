#include "inertc/deck/weight_span.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace inertc {

namespace {

struct HeldSd {
  double sd = 0.0;
  int line = 0;
  Field field;
};

}  // namespace

void check_standard_error_span(const Deck& deck, Diagnostics& diags) {
  const Options& o = deck.options;
  const double option_min = std::min({o.sd_latitude, o.sd_longitude, o.sd_height});
  const double option_max = std::max({o.sd_latitude, o.sd_longitude, o.sd_height});
  std::vector<HeldSd> held;
  for (const HeldStation& h : deck.network.held) {
    // Blank fields take the 1 mm default, or the elevation's printed precision, which the
    // ranges of both already keep within the span of the options.
    if (h.sd_latitude)
      held.push_back({*h.sd_latitude, h.line, {15, 24, "latitude standard error"}});
    if (h.sd_longitude)
      held.push_back({*h.sd_longitude, h.line, {25, 34, "longitude standard error"}});
    if (h.sd_elevation)
      held.push_back({*h.sd_elevation, h.line, {35, 44, "elevation standard error"}});
  }
  double low = option_min;
  double high = option_max;
  for (const HeldSd& h : held) {
    low = std::min(low, h.sd);
    high = std::max(high, h.sd);
  }
  if (high <= kMaxStandardErrorSpan * low) return;
  // Blame the held standard error farthest (in orders of magnitude) from the options'.
  const double centre = std::sqrt(option_min * option_max);
  const auto worst = std::max_element(held.begin(), held.end(), [&](const auto& a, const auto& b) {
    return std::abs(std::log(a.sd / centre)) < std::abs(std::log(b.sd / centre));
  });
  if (worst == held.end()) return;  // the option ranges alone cannot exceed the span
  diags.add({worst->line, worst->field.first, worst->field.last, "*FX*",
             std::string(worst->field.name),
             fmt::format("a standard error within a factor {:g} of the deck's others (from {:g} "
                         "to {:g} m: SDLAT, SDLON, SDHGT and the *FX* ones), whose weights "
                         "would otherwise lie more than 12 orders of magnitude apart, too far "
                         "for the normal equations to be trusted",
                         kMaxStandardErrorSpan, low, high),
             fmt::format("{:g}", worst->sd)});
}

}  // namespace inertc
