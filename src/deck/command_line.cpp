#include "inertc/deck/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <numeric>

#include "inertc/deck/deck_error.hpp"

namespace inertc {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool looks_like_option(std::string_view argument) {
  return argument.size() > 1 && argument.front() == '-' &&
         !(argument[1] >= '0' && argument[1] <= '9') && argument[1] != '.';
}

}  // namespace

std::optional<std::string> nearest_option(std::string_view given,
                                          const std::vector<std::string>& known) {
  const std::string_view name = given.substr(0, given.find('='));
  std::optional<std::string> best;
  std::size_t best_distance = name.size() / 3 + 1;
  for (const std::string& option : known) {
    const std::size_t d = edit_distance(name, option);
    if (d < best_distance) {
      best_distance = d;
      best = option;
    }
  }
  return best;
}

std::string unexpected_arguments(std::string_view program, const std::vector<std::string>& extra,
                                 const std::vector<std::string>& known) {
  std::string words(program);
  const auto option = std::find_if(extra.begin(), extra.end(),
                                   [](const std::string& a) { return looks_like_option(a); });
  if (option != extra.end()) {
    words += ": unknown option " + *option;
    if (const auto near = nearest_option(*option, known)) words += " (did you mean " + *near + "?)";
    return words;
  }
  if (extra.empty()) return words + ": unexpected arguments";
  return words + ": unexpected argument \"" + extra.front() + "\"";
}

std::string plain_number(double value) {
  char text[64];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  if (error != std::errc{}) return "?";
  return std::string(text, end);
}

std::string usage_words(std::string_view program, std::string_view cli11_words) {
  std::string words(program);
  constexpr std::string_view kConversion = "Could not convert: ";
  if (cli11_words.starts_with(kConversion)) {
    const std::string_view rest = cli11_words.substr(kConversion.size());
    const auto equals = rest.find(" = ");
    if (equals != std::string_view::npos)
      return words + ": " + std::string(rest.substr(0, equals)) + ": expected a number, found " +
             quote_input(rest.substr(equals + 3));
  }
  return words + ": " + std::string(cli11_words);
}

std::string system_reason(int error_number) {
  return std::strerror(error_number);
}

}  // namespace inertc
