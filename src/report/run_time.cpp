#include "inertc/report/run_time.hpp"

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

#include "inertc/deck/deck_error.hpp"

namespace inertc {

RunTime run_time(const char* source_date_epoch, std::int64_t now_utc_seconds) {
  if (source_date_epoch == nullptr) return {now_utc_seconds, false};
  const std::string_view text(source_date_epoch);
  std::int64_t seconds = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  if (text.empty() || text.front() == '-' || error != std::errc() ||
      end != text.data() + text.size())
    throw std::invalid_argument(
        "SOURCE_DATE_EPOCH must be a non-negative integer number of "
        "seconds, found " +
        quote_input(text));
  return {seconds, true};
}

}  // namespace inertc
