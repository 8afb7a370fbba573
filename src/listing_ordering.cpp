#include "inertc/listing_ordering.hpp"

#include <fmt/format.h>

namespace inertc {

namespace {

std::string reduction(std::int64_t before, std::int64_t after) {
  if (before <= 0) return "";
  return fmt::format("{:>8.1f} %",
                     100.0 * static_cast<double>(before - after) / static_cast<double>(before));
}

}  // namespace

void write_ordering(Listing& listing, const OrderingReport& report, bool print_time) {
  listing.section(Section::Reordering);
  listing.line(fmt::format(" METHOD OF REORDERING                {}", report.method));
  listing.line(fmt::format(" UNKNOWNS                            {:>12}", report.unknowns));
  listing.line(fmt::format(
      " NON-ZEROS OF THE NORMAL MATRIX      {:>12}   (LOWER TRIANGLE, DIAGONAL INCLUDED)",
      report.nonzeros));
  listing.line();
  listing.line(fmt::format("                                     {:>12}  {:>12}  {:>10}", "BEFORE",
                           "AFTER", "REDUCTION"));
  listing.line(fmt::format(" PROFILE                             {:>12}  {:>12}  {}",
                           report.profile_before, report.profile_after,
                           reduction(report.profile_before, report.profile_after)));
  listing.line(fmt::format(" HALF-BANDWIDTH                      {:>12}  {:>12}  {}",
                           report.bandwidth_before, report.bandwidth_after,
                           reduction(report.bandwidth_before, report.bandwidth_after)));
  listing.line();
  listing.line(fmt::format(" NON-ZEROS OF THE CHOLESKY FACTOR    {:>12}", report.factor_nonzeros));
  listing.line(
      print_time
          ? fmt::format(" TIME TAKEN (ORDERING AND ANALYSIS)  {:>12.3f} s", report.seconds)
          : std::string(
                " TIME TAKEN (ORDERING AND ANALYSIS)  NOT PRINTED (SOURCE_DATE_EPOCH IS SET)"));
  listing.line();
}

}  // namespace inertc
