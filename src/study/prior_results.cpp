#include "inertc/study/prior_results.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "inertc/deck/deck_error.hpp"

namespace inertc {

PriorResultsError::PriorResultsError(int line, int column, const std::string& message)
    : std::runtime_error("line " + std::to_string(line) + ", column " + std::to_string(column) +
                         ": " + message),
      line_(line),
      column_(column) {}

namespace {

struct Token {
  std::string text;
  int column = 0;  ///< 1-based
};

std::vector<Token> tokens_of(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    tokens.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
  }
  return tokens;
}

bool is_integer(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int parse_df(const Token& t, int line) {
  if (!is_integer(t.text) || t.text.size() > 9)
    throw PriorResultsError(
        line, t.column,
        "expected the degrees of freedom, a whole number > 0, found " + quote_input(t.text));
  const int df = std::stoi(t.text);
  if (df <= 0)
    throw PriorResultsError(line, t.column, "the degrees of freedom must be > 0, found " + t.text);
  return df;
}

double parse_number(const Token& t, int line, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(t.text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != t.text.size() || !std::isfinite(value) || value < 0.0)
    throw PriorResultsError(line, t.column,
                            "expected " + what + ", a number >= 0, found " + quote_input(t.text));
  return value;
}

// The fields of one line without its comment and adjustment number; none for a blank line
// or a comment alone (a line of an adjustment number alone has no fields, and is an error).
std::optional<std::vector<Token>> fields_of(std::string_view line) {
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::vector<Token> t = tokens_of(line);
  if (t.empty()) return std::nullopt;
  // An optional leading adjustment number, as Appendix 1 prints it.
  if (is_integer(t.front().text)) t.erase(t.begin());
  return t;
}

void check_field_count(const std::vector<Token>& t, int line) {
  if (t.size() < 3 || t.size() > 4)
    throw PriorResultsError(line, t.empty() ? 1 : t.front().column,
                            "expected CODE DF VARIANCE_OF_UNIT_WEIGHT or CODE DF VTPV "
                            "VARIANCE_OF_UNIT_WEIGHT, found " +
                                std::to_string(t.size()) + " fields");
}

StudyRow row_of_code(const Token& t, int line) {
  const auto code = SchemeCode::parse(t.text);
  if (!code)
    throw PriorResultsError(line, t.column,
                            "expected a scheme code of three or nine letters A-F ('-' for off), "
                            "found " +
                                quote_input(t.text));
  StudyRow row;
  row.scheme = *code;
  row.code = code->to_string();
  return row;
}

// The numbers after the code: DF, V'PV if given, the variance of unit weight.
void read_numbers(StudyRow& row, const std::vector<Token>& t, int line) {
  row.degrees_of_freedom = parse_df(t[1], line);
  const double variance = parse_number(t.back(), line, "the variance of unit weight");
  row.variance_of_unit_weight = variance;
  row.vtpv = t.size() == 4 ? parse_number(t[2], line, "V'PV") : variance * row.degrees_of_freedom;
  if (!(row.vtpv > 0.0))
    throw PriorResultsError(line, t.back().column, "V'PV must be > 0 for an F-test");
  // The variance times DF can overflow where each is finite (1e308 x 10).
  if (!std::isfinite(row.vtpv))
    throw PriorResultsError(line, t.back().column,
                            "V'PV = DF x the variance of unit weight overflows (above 1.8e308)");
}

}  // namespace

std::vector<StudyRow> read_prior_results(std::string_view text) {
  std::vector<StudyRow> rows;
  std::map<std::string, int> seen;  // code -> the line that gave it
  int number = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    const std::optional<std::vector<Token>> fields = fields_of(line);
    if (!fields) continue;
    const std::vector<Token>& t = *fields;
    check_field_count(t, number);
    StudyRow row = row_of_code(t[0], number);
    if (const auto [it, fresh] = seen.emplace(row.code, number); !fresh)
      throw PriorResultsError(
          number, t[0].column,
          "scheme " + row.code + " already given on line " + std::to_string(it->second));
    read_numbers(row, t, number);
    rows.push_back(std::move(row));
  }
  return rows;
}

Study compare_prior_results(std::vector<StudyRow> rows, double alpha) {
  std::vector<SchemeCode> schemes;
  for (const StudyRow& r : rows) schemes.push_back(r.scheme);
  const NestingTest nested = [schemes](std::size_t coarse, std::size_t fine) {
    return letters_nest(schemes[coarse], schemes[fine]);
  };
  return analyse_study(std::move(rows), nested, NestingBasis::Letters, alpha);
}

}  // namespace inertc
