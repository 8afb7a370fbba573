#include "inertc/report/listing_ordering.hpp"

#include <fmt/format.h>

#include "inertc/solve/ordering_report.hpp"

namespace inertc {

std::string ordering_reduction(std::int64_t before, std::int64_t after) {
  if (before <= 0) return "";
  return fmt::format("{:>8.1f} %",
                     100.0 * static_cast<double>(before - after) / static_cast<double>(before));
}

void write_ordering(Listing& listing, const OrderingReport& report, bool print_time) {
  listing.section(Section::Reordering);
  const bool automatic = !report.candidates.empty();
  listing.line(fmt::format(" METHOD OF REORDERING                {}{}", report.method,
                           automatic ? "   (ORDER=AUTO: THE CANDIDATE WHOSE FACTOR TAKES THE "
                                       "FEWEST OPERATIONS)"
                                     : ""));
  listing.line(fmt::format(" UNKNOWNS                            {:>12}", report.unknowns));
  listing.line(fmt::format(
      " NON-ZEROS OF THE NORMAL MATRIX      {:>12}   (LOWER TRIANGLE, DIAGONAL INCLUDED)",
      report.nonzeros));
  listing.line();
  if (automatic) {
    listing.line(
        fmt::format(" CANDIDATES OF ORDER=AUTO            {:>12}  {:>12}", "FACTOR", "OPERATIONS"));
    listing.line(
        fmt::format("                                     {:>12}  {:>12}", "NON-ZEROS", "(FLOPS)"));
    for (const OrderingCandidate& c : report.candidates)
      listing.line(fmt::format("   {:<33} {:>12.0f}  {:>12.4E}{}", c.name, c.factor_nonzeros,
                               c.flops, c.name == report.method ? "   TAKEN" : ""));
    listing.line();
  }
  const bool banker = report.profile_banker && report.bandwidth_banker;
  listing.line(fmt::format("                                     {:>12}  {:>12}  {:>10}{}",
                           "BEFORE", "AFTER", "REDUCTION", banker ? "        BANKER" : ""));
  listing.line(fmt::format(" PROFILE                             {:>12}  {:>12}  {}{}",
                           report.profile_before, report.profile_after,
                           ordering_reduction(report.profile_before, report.profile_after),
                           banker ? fmt::format("  {:>12}", *report.profile_banker) : ""));
  listing.line(fmt::format(" HALF-BANDWIDTH                      {:>12}  {:>12}  {}{}",
                           report.bandwidth_before, report.bandwidth_after,
                           ordering_reduction(report.bandwidth_before, report.bandwidth_after),
                           banker ? fmt::format("  {:>12}", *report.bandwidth_banker) : ""));
  if (banker)
    listing.line(
        " (BANKER: THE PROFILE AND HALF-BANDWIDTH OF BANKER'S ORDERING, THE MEASURE OF THESIS "
        "4.1)");
  listing.line();
  listing.line(fmt::format(" NON-ZEROS OF THE CHOLESKY FACTOR    {:>12}", report.factor_nonzeros));
  if (report.covariance_factor_nonzeros)
    listing.line(fmt::format(
        " AND OF THE FACTOR AT THE SOLUTION   {:>12}   (ORDERED BY {}, WITH THE PAIRS OF UNKNOWNS "
        "THE COVARIANCES NEED)",
        *report.covariance_factor_nonzeros, report.covariance_ordering));
  listing.line(
      print_time
          ? fmt::format(" TIME TAKEN (ORDERING AND ANALYSIS)  {:>12.3f} s", report.seconds)
          : std::string(
                " TIME TAKEN (ORDERING AND ANALYSIS)  NOT PRINTED (SOURCE_DATE_EPOCH IS SET)"));
  listing.line();
}

}  // namespace inertc
