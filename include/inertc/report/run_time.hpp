#pragma once
/// \file run_time.hpp
/// The date and time a run reports in its page headings. It honours SOURCE_DATE_EPOCH
/// (https://reproducible-builds.org/specs/source-date-epoch/) so that two runs of one deck give
/// the same listing byte for byte; the caller reads the environment and the clock, this is a
/// pure function of what it is given.

#include <cstdint>

namespace inertc {

struct RunTime {
  std::int64_t utc_seconds = 0;  ///< seconds since 1970-01-01 00:00:00 UTC
  /// SOURCE_DATE_EPOCH was set: the listing must not vary, so it prints no processor time.
  bool reproducible = false;
};

/// \param source_date_epoch the value of SOURCE_DATE_EPOCH, or nullptr when it is not set
/// \param now_utc_seconds the current time, seconds since 1970-01-01 00:00:00 UTC
/// Throws std::invalid_argument when the variable is set but is not a non-negative decimal
/// integer (the specification asks to fail rather than guess).
[[nodiscard]] RunTime run_time(const char* source_date_epoch, std::int64_t now_utc_seconds);

}  // namespace inertc
