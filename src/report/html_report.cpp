// The HTML page of a run (html_report.hpp): the JSON's members as tables, the listing's summary
// with links, the network map as SVG.
#include "inertc/report/html_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/fgcc.hpp"
#include "inertc/deck/angle.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/deck/version.hpp"
#include "inertc/report/format.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/listing_ordering.hpp"
#include "inertc/report/listing_quality.hpp"
#include "inertc/report/network_figure.hpp"
#include "inertc/report/quality_report.hpp"
#include "inertc/results/network_map.hpp"
#include "inertc/results/run_results.hpp"

namespace inertc {

namespace {

std::string esc(std::string_view text) {
  return markup_escaped(text);
}

std::string trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(' ');
  if (a == std::string_view::npos) return {};
  return std::string(s.substr(a, s.find_last_not_of(' ') - a + 1));
}

// ------------------------------------------------------------------ numbers and cells

bool ends_with(std::string_view text, std::string_view tail) {
  return text.size() >= tail.size() && text.substr(text.size() - tail.size()) == tail;
}

// A length ratio as the listing writes it, or nullopt for a member that is not one: the
// denominators a of 1:a of sections 9 and 15 in the listing's style (truncated, capped at
// >1:10,000,000), the study's in its own (no cap), and a length's change over its length
// (section 14) as the listing inverts it. The helpers are the listing's own, so that the page
// and the listing cannot disagree about a ratio.
std::optional<std::string> listed_ratio(std::string_view table, std::string_view key, double v) {
  if (key == "external_length_ratio" || key == "largest_length_sd_ratio")
    return length_ratio_text(v);
  constexpr std::array<std::string_view, 6> kDenominators{
      "ratio_propagated",     "ratio_shift",     "ratio_propagated_posterior",
      "min_ratio_propagated", "min_ratio_shift", "min_ratio_propagated_posterior"};
  if (std::find(kDenominators.begin(), kDenominators.end(), key) == kDenominators.end())
    return std::nullopt;
  return ratio_text(RelativeAccuracy{v},
                    table == "study-study-schemes" ? kStudyRatio : kListingRatio);
}

// The rounding a number is shown with, by what its JSON key says it is (and, for a ratio, by
// the table it is in); the cell's data-v keeps every digit.
std::string shown_number(std::string_view table, std::string_view key, double v) {
  if (!std::isfinite(v)) return fmt::format("{}", v);
  if (std::optional<std::string> ratio = listed_ratio(table, key, v)) return *std::move(ratio);
  if (key == "latitude_deg" || key == "longitude_deg") return fmt::format("{:.8f}", v);
  if (ends_with(key, "_m2")) return fmt::format("{:.3e}", v);
  if (ends_with(key, "_m") || key.find("_m.") != std::string_view::npos)
    return fmt::format("{:.4f}", v);
  if (ends_with(key, "_deg")) return fmt::format("{:.2f}", v);
  const double a = std::abs(v);
  if (a == 0.0) return "0";
  if (a >= 1e-3 && a < 1e7) return fmt::format("{:.6g}", v);
  return fmt::format("{:.4e}", v);
}

// A number as a cell's content: shown rounded, every digit in data-v (the JSON's own text).
std::string number_span(std::string_view table, std::string_view key, const Json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  return fmt::format("<span data-v=\"{}\">{}</span>", v.dump(),
                     esc(shown_number(table, key, v.get<double>())));
}

struct Links {
  std::set<int> line_ids;     // deck lines that have a reading row
  std::set<int> station_ids;  // SSNs that have a station row
  std::set<int> line_rows;    // the deck lines whose row has been given its id
};

std::string line_link(const Links& links, int line) {
  if (links.line_ids.count(line)) return fmt::format("<a href=\"#line-{0}\">{0}</a>", line);
  return std::to_string(line);
}

// Any JSON value as the content of a cell of the table `table`.
std::string value_text(std::string_view table, std::string_view key, const Json& v,
                       const Links& links) {
  if (v.is_null()) return "&#8211;";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number()) {
    if (key == "deck_line" && v.is_number_integer()) return line_link(links, v.get<int>());
    if (key == "ssn" && v.is_number_integer() && links.station_ids.count(v.get<int>()))
      return fmt::format("<a href=\"#station-{0}\">{0}</a>", v.get<int>());
    return number_span(table, key, v);
  }
  if (v.is_string()) return esc(v.get<std::string>());
  if (v.is_array()) {
    std::string out;
    for (const Json& e : v) {
      if (!out.empty()) out += e.is_array() ? "; " : " ";
      out += value_text(table, key, e, links);
    }
    return out;
  }
  std::string out;  // an object inside a cell: its members in words
  for (const auto& [k, e] : v.items()) {
    if (!out.empty()) out += ", ";
    out += esc(k) + " " + value_text(table, k, e, links);
  }
  return out;
}

// A number alone in its cell keeps its digits in the cell's own data-v (the page's size is
// mostly such cells: a 40 x 40 grid has half a million).
std::string cell(std::string_view table, std::string_view key, const Json& v, const Links& links) {
  if (v.is_number_float())
    return fmt::format("<td data-v=\"{}\">{}</td>", v.dump(),
                       esc(shown_number(table, key, v.get<double>())));
  const bool right = v.is_number() || (v.is_array() && !v.empty() && v.front().is_number());
  return fmt::format("<td{}>{}</td>", right ? " class=\"n\"" : "",
                     value_text(table, key, v, links));
}

// The listing's words for a JSON member, as the printed section heads its column (units in
// the heading, as the listing writes them). A member is looked up as "table|member" first
// (the table's id: "number" is the ITERATION of section 4 and the OBS. NO. of section 8), then
// as the member alone; the members the listing does not print get words of the same kind.
struct Words {
  std::string_view key;
  std::string_view words;
};
constexpr std::array kWords = std::to_array<Words>({
    // Stations (section 6) and their ellipses.
    {"ssn", "SSN"},
    {"name", "NAME"},
    {"latitude_deg", "LATITUDE (DEG)"},
    {"longitude_deg", "LONGITUDE (DEG)"},
    {"elevation_m", "ELEVATION (M)"},
    {"shift_north_m", "SHIFT NORTH (M)"},
    {"shift_east_m", "SHIFT EAST (M)"},
    {"shift_up_m", "SHIFT UP (M)"},
    {"sd_north_m", "SD NORTH (M)"},
    {"sd_east_m", "SD EAST (M)"},
    {"sd_up_m", "SD UP (M)"},
    {"held", "HELD"},
    {"new", "NEW"},
    {"semi_major_m", "SEMI-MAJOR (M)"},
    {"semi_minor_m", "SEMI-MINOR (M)"},
    {"azimuth_deg", "AZIMUTH (DEG)"},
    {"semi_major_95_m", "95% MAJOR (M)"},
    {"semi_minor_95_m", "95% MINOR (M)"},
    {"up_95_m", "95% UP (M)"},
    {"confidence_semi_major_m", "SEMI-MAJOR AT CONFIDENCE= (M)"},
    {"confidence_semi_minor_m", "SEMI-MINOR AT CONFIDENCE= (M)"},
    {"confidence_up_m", "UP AT CONFIDENCE= (M)"},
    {"covariance_neu_m2", "COVARIANCE NORTH, EAST, UP (M**2)"},
    // Section 1: closures and run comparisons.
    {"leg", "LEG"},
    {"deck_line", "DECK LINE"},
    {"sequence", "SEQ"},
    {"north_m", "NORTH (M)"},
    {"east_m", "EAST (M)"},
    {"up_m", "UP (M)"},
    {"length_m", "LENGTH (M)"},
    {"ppm", "PPM"},
    {"run", "RUN"},
    {"forward_leg", "FORWARD"},
    {"reverse_leg", "REVERSE"},
    // Section 3.
    {"method", "METHOD"},
    {"factor_nonzeros", "FACTOR NON-ZEROS"},
    {"flops", "OPERATIONS (FLOPS)"},
    {"unknowns", "UNKNOWNS"},
    {"nonzeros", "NON-ZEROS OF THE NORMAL MATRIX"},
    {"profile", "PROFILE"},
    {"half_bandwidth", "HALF-BANDWIDTH"},
    {"before", "BEFORE"},
    {"after", "AFTER"},
    {"covariance_factor", "FACTOR AT THE SOLUTION"},
    {"requested", "ORDER="},
    {"banker", "BANKER"},
    // Section 4.
    {"iteration-log|number", "ITERATION"},
    {"largest_correction_m", "LARGEST CORRECTION (M)"},
    {"largest_unknown", "OF THE UNKNOWN"},
    {"largest_unknown_id", "UNKNOWN"},
    {"kind", "KIND"},
    {"component", "COMPONENT"},
    {"category", "CATEGORY"},
    {"vtpv", "VTPV"},
    {"degrees_of_freedom", "DF"},
    {"variance_of_unit_weight", "VARIANCE OF UNIT WEIGHT"},
    {"converged", "CONVERGED"},
    {"iterations", "ITERATIONS"},
    // Section 5.
    {"scheme", "SCHEME"},
    {"observations", "ALL OBSERVATIONS (N)"},
    {"observation_counts", "OBSERVATIONS"},
    {"inertial_differences", "INERTIAL COORDINATE DIFFERENCES (EQ. 3.2)"},
    {"held_coordinates", "HELD-COORDINATE OBSERVATIONS (*FX*)"},
    {"parameter_weights", "PARAMETER WEIGHTS (*PW*)"},
    {"statistics|unknowns", "ALL UNKNOWNS (U)"},
    {"unknown_counts", "UNKNOWNS"},
    {"coordinates", "STATION COORDINATES"},
    {"parameters", "SYSTEM PARAMETERS"},
    {"statistics|degrees_of_freedom", "DEGREES OF FREEDOM (DF = N - U)"},
    {"a_priori_variance", "A-PRIORI VARIANCE OF UNIT WEIGHT"},
    {"chi_square", "CHI-SQUARE TEST"},
    {"statistic", "STATISTIC"},
    {"df", "DF"},
    {"lower", "ACCEPTANCE INTERVAL, LOWER BOUND"},
    {"upper", "ACCEPTANCE INTERVAL, UPPER BOUND"},
    {"alpha", "ALPHA"},
    {"accepted", "ACCEPTED"},
    {"one_sided_upper", "ONE-SIDED TEST, UPPER BOUND"},
    {"one_sided_accepted", "ONE-SIDED TEST, ACCEPTED"},
    {"geometry", "GEOMETRY"},
    {"poorly_determined", "POORLY DETERMINED UNKNOWNS"},
    {"unknown", "UNKNOWN"},
    {"unknown_id", "UNKNOWN"},
    {"determinacy", "DETERMINACY"},
    {"pivot_ratio", "PIVOT RATIO IN THIS ORDER"},
    // Section 7.
    {"parameters-parameters|number", "NUMBER"},
    {"number", "NUMBER"},
    {"unit", "UNIT"},
    {"value", "VALUE"},
    {"sd", "SD"},
    {"value_over_sd", "VALUE/SD"},
    {"legs", "LEGS USING IT"},
    // Section 8.
    {"residuals|number", "OBS. NO."},
    {"residuals|from", "FROM SSN"},
    {"residuals|to", "TO SSN"},
    {"v", "V = C - O (M)"},
    {"sd_v", "SD OF V (M)"},
    {"v_over_sd", "V/SDV"},
    {"redundancy", "REDUNDANCY"},
    // Section 9.
    {"from", "FROM"},
    {"to", "TO"},
    {"sd_m", "SD (M)"},
    {"ratio_propagated", "1:A BY SD"},
    {"shift_m", "SHIFT (M)"},
    {"ratio_shift", "1:A BY SHIFT"},
    {"three_sigma_m", "3 SIGMA (M)"},
    {"sd_posterior_m", "SD, A-POSTERIORI (M)"},
    {"ratio_propagated_posterior", "1:A BY SD, A-POSTERIORI"},
    {"min_ratio_propagated", "MINIMUM LRA, PROPAGATED, A-PRIORI"},
    {"min_ratio_shift", "MINIMUM LRA, FROM SHIFTS"},
    {"min_ratio_propagated_posterior", "MINIMUM LRA, PROPAGATED, A-POSTERIORI"},
    {"min_propagated_line", "LINE OF THE MINIMUM, PROPAGATED"},
    {"min_shift_line", "LINE OF THE MINIMUM, FROM SHIFTS"},
    {"fgcc_class", "FGCC ORDER AND CLASS"},
    {"length_relative_accuracies", "LENGTH RELATIVE ACCURACIES"},
    {"relative_ellipses", "RELATIVE ERROR ELLIPSES"},
    {"error_ellipses", "ERROR ELLIPSES"},
    {"network_cm", "NETWORK (CM)"},
    {"local_cm", "LOCAL (CM)"},
    // Section 13.
    {"blunders-flagged|deck_line", "LINE"},
    {"blunders-readings|deck_line", "LINE"},
    {"blunders-suspects|deck_line", "LINE"},
    {"blunders-rounds|deck_line", "LINE"},
    {"blunders-flagged|statistic", "T(Q=3)"},
    {"blunders-readings|statistic", "T(Q=3)"},
    {"blunders-suspects|statistic", "T(Q=3)"},
    {"round", "ROUND"},
    {"critical_value", "CRITICAL"},
    {"p_value", "P"},
    {"p_value_family", "P (LIST)"},
    {"f_statistic", "F"},
    {"blunder_north_m", "NORTH (M)"},
    {"blunder_east_m", "EAST (M)"},
    {"blunder_up_m", "UP (M)"},
    {"blunder_sd_m", "SD (M)"},
    {"north", "NORTH"},
    {"east", "EAST"},
    {"up", "UP"},
    {"left_out", "LEFT OUT"},
    {"testable", "TESTABLE"},
    {"rejected", "REJECTED"},
    {"w", "W"},
    {"tau", "TAU"},
    {"w_rejected", "W REJECTED"},
    {"tau_rejected", "TAU REJECTED"},
    {"alpha0", "ALPHA0 (PER DIFFERENCE)"},
    {"beta0", "BETA0"},
    {"lambda0", "LAMBDA0"},
    {"critical_w", "W-TEST OF A DIFFERENCE (BAARDA), |W| >"},
    {"critical_tau", "TAU-TEST OF A DIFFERENCE (POPE), |TAU| >"},
    {"q", "Q"},
    {"alpha_q", "LEVEL OF THE T(Q=3) TEST"},
    {"critical_q", "T(Q=3) TEST OF A READING (TEUNISSEN), T >"},
    {"critical_f", "ITS F FORM (A-POSTERIORI VARIANCE), F >"},
    {"readings_tested", "READINGS TESTED"},
    {"rejected_first_round", "REJECTED IN THE FIRST ROUND"},
    {"expected_rejections", "EXPECTED WITHOUT BLUNDERS"},
    {"snoop", "SNOOP="},
    {"level", "LEVEL"},
    {"mode", "SNOOPLEVEL="},
    {"alpha_family", "ALPHAF"},
    {"alpha_reading", "PER READING"},
    {"per_reading_alpha_q", "PER READING (B-METHOD), LEVEL"},
    {"per_reading_critical_q", "PER READING (B-METHOD), T(Q=3) >"},
    {"simulations", "SIMULATIONS"},
    {"suspect_limit", "SUSPECT LIMIT"},
    {"suspects", "SUSPECT READINGS"},
    {"stopped", "STOPPED"},
    {"without_suspects", "WITHOUT THE SUSPECTS"},
    {"flagged", "FLAGGED, NOT SUSPECT"},
    {"readings", "READING STATISTICS"},
    {"differences", "DIFFERENCES (W- AND TAU-TESTS)"},
    // Section 14.
    {"reliability|deck_line", "LINE"},
    {"mdb_m", "MDB (M)"},
    {"mdb_north_m", "MDB NORTH (M)"},
    {"mdb_east_m", "MDB EAST (M)"},
    {"mdb_up_m", "MDB UP (M)"},
    {"mdb_vector_m", "MDB VECTOR NORTH, EAST, UP (M)"},
    {"bias_to_noise_ratio", "BIAS TO NOISE"},
    {"external_coordinate_m", "SHIFT (M)"},
    {"external_ssn", "SSN OF THE SHIFT"},
    {"external_component", "COMPONENT"},
    {"external_length_ratio", "LENGTH"},
    {"external_line", "LINE"},
    {"external_reliability", "EXTERNAL RELIABILITY"},
    {"option", "EXTERNAL="},
    {"testable_readings", "TESTABLE READINGS"},
    {"exact_limit", "AT MOST"},
    // Section 11: the study and the search.
    {"study-study-schemes|variance_of_unit_weight", "VARIANCE"},
    {"chi_square_accepted", "CHI-SQUARE"},
    {"study-study-schemes|min_ratio_shift", "MIN RATIO (SHIFT)"},
    {"fine", "FINE"},
    {"coarse", "COARSE"},
    {"probability", "PROBABILITY"},
    {"preferred", "PREFERRED ALLOCATION"},
    {"indistinguishable", "INDISTINGUISHABLE"},
    {"nesting", "NESTING OF SCHEMES CHECKED FROM THE"},
    {"confidence_set_finest", "FINEST SCHEME"},
    {"in_confidence_set", "IN THE CONFIDENCE SET"},
    // Section 1: the deck.
    {"title", "TITLE"},
    {"ellipsoid", "ELLIPSOID"},
    {"a_m", "A (M)"},
    {"inverse_flattening", "1/F"},
    {"stations", "STATIONS"},
    {"known_stations", "KNOWN STATIONS"},
    {"new_stations", "NEW STATIONS"},
    {"held_stations", "HELD STATIONS"},
    {"runs", "RUNS"},
    {"allocation", "PARAMETER ALLOCATION"},
    {"source", "SOURCE"},
    {"parameters_per_category", "PARAMETERS PER CATEGORY S1..S9"},
    {"options", "OPTIONS IN FORCE"},
    {"sd_latitude_m", "SDLAT (M)"},
    {"sd_longitude_m", "SDLON (M)"},
    {"sd_height_m", "SDHT (M)"},
    {"variance", "VARIANCE="},
    {"max_iterations", "MAXITER"},
    {"converge_m", "CONVERGE (M)"},
    {"order", "ORDER"},
    {"model", "MODEL"},
    {"t0", "T0"},
    {"print", "PRINT"},
    {"numbers", "NUMBERS"},
    {"confidence", "CONFIDENCE"},
    {"ellipses", "ELLIPSES"},
    {"warnings", "WARNINGS"},
    {"unobserved_stations", "STATIONS WITHOUT A READING"},
    {"closures", "CLOSURES"},
    {"run_comparisons", "FORWARD MINUS REVERSE"},
});

// A member's words by kWords, or, for a member it lacks, its name in capitals with its unit.
std::string member_words(std::string_view table, std::string_view key) {
  const std::string contextual = std::string(table) + "|" + std::string(key);
  for (const Words& w : kWords)
    if (w.key == contextual) return std::string(w.words);
  for (const Words& w : kWords)
    if (w.key == key) return std::string(w.words);
  std::string unit;
  if (ends_with(key, "_m2")) {
    unit = " (M**2)";
    key.remove_suffix(3);
  } else if (ends_with(key, "_m")) {
    unit = " (M)";
    key.remove_suffix(2);
  } else if (ends_with(key, "_cm")) {
    unit = " (CM)";
    key.remove_suffix(3);
  } else if (ends_with(key, "_deg")) {
    unit = " (DEG)";
    key.remove_suffix(4);
  }
  std::string words(key);
  for (char& c : words) c = c == '_' ? ' ' : static_cast<char>(std::toupper(c));
  return words + unit;
}

// A column or row heading: "profile.before" (a member of a member) is "PROFILE: BEFORE", and
// "blunder_sd_m.north" is "SD: NORTH (M)", the unit at the end.
std::string heading(std::string_view table, std::string_view key) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) return esc(member_words(table, key));
  std::string outer = member_words(table, key.substr(0, dot));
  std::string unit;
  if (const auto bracket = outer.rfind(" ("); bracket != std::string::npos && outer.back() == ')') {
    unit = outer.substr(bracket);
    outer.resize(bracket);
  }
  return esc(outer + ": " + member_words(table, key.substr(dot + 1)) + unit);
}

bool is_table(const Json& v) {
  return v.is_array() && !v.empty() &&
         std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_object(); });
}

// ------------------------------------------------------------------ tables

struct TableRows {
  // Attributes of a row (data-ssn, id="line-N"), given the row.
  std::string (*attributes)(const Json& row, Links& links) = nullptr;
  // The columns the listing prints, first and in its order; the JSON's others after them.
  std::vector<std::string_view> first = {};
};

constexpr std::size_t kOpenRows = 60;  // longer tables start collapsed

// An array of objects as a table: one column per member, nested objects flattened as
// "member.sub" (data-k names the member so that a script finds the JSON's value).
std::string object_table(std::string_view id, std::string_view caption, const Json& rows,
                         Links& links, const TableRows& how = {}) {
  std::vector<std::string> keys;
  std::vector<std::pair<std::string, std::string>> flat;  // column -> (member, sub)
  for (const Json& row : rows)
    for (const auto& [k, v] : row.items()) {
      if (v.is_object() && !v.empty() &&
          std::none_of(v.begin(), v.end(), [](const Json& e) { return e.is_structured(); })) {
        for (const auto& [sub, ignored] : v.items()) {
          const std::string name = k + "." + sub;
          if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
            keys.push_back(name);
            flat.emplace_back(k, sub);
          }
        }
      } else if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
        keys.push_back(k);
        flat.emplace_back(k, "");
      }
    }
  for (auto at = how.first.rbegin(); at != how.first.rend(); ++at) {
    const auto it = std::find(keys.begin(), keys.end(), *at);
    if (it == keys.end()) continue;
    const auto column = it - keys.begin();
    std::rotate(keys.begin(), it, it + 1);
    std::rotate(flat.begin(), flat.begin() + column, flat.begin() + column + 1);
  }
  std::string out;
  const bool open = rows.size() <= kOpenRows;
  out += fmt::format("<details class=\"table\"{}><summary>{} ({} rows)</summary>\n",
                     open ? " open" : "", esc(caption), rows.size());
  out += fmt::format("<table id=\"{}\" class=\"sortable\"><thead><tr>", id);
  for (const std::string& k : keys)
    out += fmt::format("<th scope=\"col\" data-k=\"{}\">{}</th>", esc(k), heading(id, k));
  out += "</tr></thead>\n<tbody>\n";
  for (const Json& row : rows) {
    out += "<tr";
    if (how.attributes) out += how.attributes(row, links);
    out += ">";
    for (const auto& [member, sub] : flat) {
      const auto it = row.find(member);
      if (it == row.end()) {
        out += "<td></td>";
        continue;
      }
      if (sub.empty()) {
        out += cell(id, member, *it, links);
      } else {
        const auto s = it->find(sub);
        out += s == it->end() ? std::string("<td></td>") : cell(id, member + "." + sub, *s, links);
      }
    }
    out += "</tr>\n";
  }
  out += "</tbody></table></details>\n";
  return out;
}

// The scalar members of an object (nested objects of scalars flattened) as a two-column table,
// its arrays of objects as tables after it.
std::string member_tables(std::string_view id, std::string_view caption, const Json& object,
                          Links& links) {
  std::string scalars;
  std::string tables;
  const auto scalar_row = [&](const std::string& key, const Json& v) {
    scalars += fmt::format("<tr data-k=\"{}\"><th scope=\"row\">{}</th>{}</tr>\n", esc(key),
                           heading(id, key), cell(id, key, v, links));
  };
  for (const auto& [k, v] : object.items()) {
    if (is_table(v)) {
      tables += object_table(std::string(id) + "-" + k, member_words(id, k), v, links);
    } else if (v.is_object()) {
      bool flat = std::none_of(v.begin(), v.end(), [](const Json& e) { return is_table(e); });
      if (flat) {
        for (const auto& [sub, e] : v.items()) scalar_row(k + "." + sub, e);
      } else {
        tables += member_tables(std::string(id) + "-" + k, member_words(id, k), v, links);
      }
    } else if (v.is_array() && v.empty()) {
      scalar_row(k, "none");
    } else {
      scalar_row(k, v);
    }
  }
  std::string out;
  if (!scalars.empty())
    out += fmt::format(
        "<table id=\"{}\" class=\"values\"><caption>{}</caption><thead><tr><th scope=\"col\">"
        "QUANTITY</th><th scope=\"col\">VALUE</th></tr></thead>\n<tbody>\n{}</tbody></table>\n",
        id, esc(caption), scalars);
  return out + tables;
}

// The members `keys` of `object` (those it has), as member_tables() lays them out.
std::string members(std::string_view id, std::string_view caption, const Json& object,
                    std::initializer_list<const char*> keys, Links& links) {
  Json part = Json::object();
  for (const char* k : keys)
    if (object.contains(k)) part[k] = object.at(k);
  return member_tables(id, caption, part, links);
}

// ------------------------------------------------------------------ tables in the listing's layout

// `key` ("a" or "a.b") of `object`, or null when it has none.
const Json* find_member(const Json& object, std::string_view key) {
  const auto dot = key.find('.');
  const auto it = object.find(std::string(key.substr(0, dot)));
  if (it == object.end()) return nullptr;
  if (dot == std::string_view::npos) return &*it;
  const auto sub = it->find(std::string(key.substr(dot + 1)));
  return sub == it->end() ? nullptr : &*sub;
}

struct Listed {
  std::string_view key;    // the member of the table's object, "a" or "a.b"
  std::string_view words;  // the listing's words for it
};

// Members of `object` as a two-column table, one row per member it has, headed by the listing's
// words and in the listing's order (data-k names the member); empty when it has none of them.
std::string listed_values(std::string_view id, std::string_view caption, const Json& object,
                          std::initializer_list<Listed> rows, const Links& links) {
  std::string body;
  for (const Listed& r : rows)
    if (const Json* v = find_member(object, r.key))
      body += fmt::format("<tr data-k=\"{}\"><th scope=\"row\">{}</th>{}</tr>\n", esc(r.key),
                          esc(r.words), cell(id, r.key, *v, links));
  if (body.empty()) return {};
  return fmt::format(
      "<table id=\"{}\" class=\"values\"><caption>{}</caption><thead><tr><th scope=\"col\">"
      "QUANTITY</th><th scope=\"col\">VALUE</th></tr></thead>\n<tbody>\n{}</tbody></table>\n",
      id, esc(caption), body);
}

// A cell that names its member ("profile.before") in its own data-k, for a table whose rows and
// columns are both members.
std::string keyed_cell(const std::string& key, const Json& v, const Links& links) {
  return fmt::format("<td data-k=\"{}\"{}", esc(key), cell("", key, v, links).substr(3));
}

// `object` without the members `keys`.
Json without(const Json& object, std::initializer_list<std::string_view> keys) {
  Json rest = Json::object();
  for (const auto& [k, v] : object.items())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) rest[k] = v;
  return rest;
}

// ------------------------------------------------------------------ section 3

// Section 3 as the listing prints it (write_ordering): the method and the normal matrix, the
// candidates of ORDER=AUTO, the profile and half-bandwidth before and after the reordering (the
// listing's own reduction), and the factor.
std::string ordering_tables(const Json& ordering, Links& links) {
  std::string out = listed_values("ordering", "Reordering", ordering,
                                  {{"method", "METHOD OF REORDERING"},
                                   {"requested", "ORDER="},
                                   {"unknowns", "UNKNOWNS"},
                                   {"nonzeros", "NON-ZEROS OF THE NORMAL MATRIX"}},
                                  links);
  if (is_table(ordering.value("candidates", Json()))) {
    const std::string taken = ordering.value("method", "");
    std::string rows;
    for (const Json& c : ordering.at("candidates")) {
      rows += "<tr>";
      for (const char* k : {"method", "factor_nonzeros", "flops"})
        rows += c.contains(k) ? cell("ordering-candidates", k, c.at(k), links) : "<td></td>";
      rows += c.value("method", "") == taken ? "<td>TAKEN</td></tr>\n" : "<td></td></tr>\n";
    }
    out += fmt::format(
        "<table id=\"ordering-candidates\"><caption>Candidates of ORDER=AUTO: the one whose "
        "factor takes the fewest operations is taken</caption><thead><tr><th scope=\"col\" "
        "data-k=\"method\">CANDIDATES OF ORDER=AUTO</th><th scope=\"col\" data-k=\""
        "factor_nonzeros\">FACTOR NON-ZEROS</th><th scope=\"col\" data-k=\"flops\">OPERATIONS "
        "(FLOPS)</th><th scope=\"col\">TAKEN</th></tr></thead>\n<tbody>\n{}</tbody></table>\n",
        rows);
  }
  const Json* banker = find_member(ordering, "banker");
  std::string measures;
  for (const auto& [key, words] : {std::pair<const char*, const char*>{"profile", "PROFILE"},
                                   {"half_bandwidth", "HALF-BANDWIDTH"}}) {
    const Json* m = find_member(ordering, key);
    if (!m || !m->is_object()) continue;
    measures += fmt::format("<tr data-k=\"{}\"><th scope=\"row\">{}</th>", key, words);
    for (const char* when : {"before", "after"})
      measures += m->contains(when)
                      ? keyed_cell(fmt::format("{}.{}", key, when), m->at(when), links)
                      : std::string("<td></td>");
    const Json before = m->value("before", Json()), after = m->value("after", Json());
    measures += before.is_number_integer() && after.is_number_integer()
                    ? fmt::format("<td class=\"n\">{}</td>",
                                  esc(trimmed(ordering_reduction(before.get<std::int64_t>(),
                                                                 after.get<std::int64_t>()))))
                    : std::string("<td></td>");
    if (banker)
      measures += banker->contains(key)
                      ? keyed_cell(fmt::format("banker.{}", key), banker->at(key), links)
                      : std::string("<td></td>");
    measures += "</tr>\n";
  }
  if (!measures.empty())
    out += fmt::format(
        "<table id=\"ordering-measures\"><caption>Profile and half-bandwidth of the normal "
        "matrix</caption><thead><tr><th scope=\"col\"></th><th scope=\"col\" data-k=\"before\">"
        "BEFORE</th><th scope=\"col\" data-k=\"after\">AFTER</th><th scope=\"col\">REDUCTION"
        "</th>{}</tr></thead>\n<tbody>\n{}</tbody></table>\n{}",
        banker ? "<th scope=\"col\" data-k=\"banker\">BANKER</th>" : "", measures,
        banker ? "<p>(BANKER: THE PROFILE AND HALF-BANDWIDTH OF BANKER'S ORDERING, THE MEASURE "
                 "OF THESIS 4.1)</p>\n"
               : "");
  out += listed_values("ordering-factor", "The factor", ordering,
                       {{"factor_nonzeros", "NON-ZEROS OF THE CHOLESKY FACTOR"},
                        {"covariance_factor.factor_nonzeros", "AND OF THE FACTOR AT THE SOLUTION"},
                        {"covariance_factor.method", "ORDERED BY"},
                        {"seconds", "TIME TAKEN (ORDERING AND ANALYSIS) (S)"}},
                       links);
  // Anything else the JSON has (nothing today): its members as the other sections show them.
  const Json rest = without(
      ordering, {"method", "requested", "unknowns", "nonzeros", "candidates", "profile",
                 "half_bandwidth", "banker", "factor_nonzeros", "covariance_factor", "seconds"});
  if (!rest.empty()) out += member_tables("ordering-other", "Reordering", rest, links);
  return out;
}

// ------------------------------------------------------------------ section 5

// Section 5 as the listing prints it (write_statistics): the observations and the unknowns
// counted, the variance of unit weight, its chi-square test, the poorly determined unknowns.
std::string statistics_tables(const Json& adjustment, Links& links) {
  std::string out = listed_values(
      "statistics-observations", "OBSERVATIONS", adjustment,
      {{"observation_counts.inertial_differences", "INERTIAL COORDINATE DIFFERENCES (EQ. 3.2)"},
       {"observation_counts.held_coordinates", "HELD-COORDINATE OBSERVATIONS (*FX*)"},
       {"observation_counts.parameter_weights", "PARAMETER WEIGHTS (*PW*)"},
       {"observations", "ALL OBSERVATIONS (N)"}},
      links);
  out += listed_values("statistics-unknowns", "UNKNOWNS", adjustment,
                       {{"unknown_counts.coordinates", "STATION COORDINATES"},
                        {"unknown_counts.parameters", "SYSTEM PARAMETERS"},
                        {"unknowns", "ALL UNKNOWNS (U)"}},
                       links);
  out += listed_values("statistics-variance", "VARIANCE OF UNIT WEIGHT", adjustment,
                       {{"degrees_of_freedom", "DEGREES OF FREEDOM (DF = N - U)"},
                        {"vtpv", "VTPV"},
                        {"a_priori_variance", "A-PRIORI VARIANCE OF UNIT WEIGHT"},
                        {"variance_of_unit_weight", "VARIANCE OF UNIT WEIGHT"}},
                       links);
  const Json chi_square = adjustment.value("chi_square", Json());
  if (chi_square.is_object())
    out += listed_values("statistics-chi_square",
                         "CHI-SQUARE TEST OF THE VARIANCE OF UNIT WEIGHT (THESIS 3.3.4), TWO-SIDED",
                         chi_square,
                         {{"alpha", "ALPHA"},
                          {"df", "DF"},
                          {"statistic", "STATISTIC"},
                          {"lower", "ACCEPTANCE INTERVAL, LOWER BOUND"},
                          {"upper", "ACCEPTANCE INTERVAL, UPPER BOUND"},
                          {"accepted", "ACCEPTED"},
                          {"one_sided_upper", "ONE-SIDED TEST (THESIS 3.3.4), UPPER BOUND"},
                          {"one_sided_accepted", "ONE-SIDED: ACCEPTED"}},
                         links);
  else
    out += listed_values(
        "statistics-chi_square_test",
        "CHI-SQUARE TEST OF THE VARIANCE OF UNIT WEIGHT (THESIS 3.3.4)", adjustment,
        {{"chi_square", "NOT MADE: THE ADJUSTMENT HAS NO DEGREES OF FREEDOM"}}, links);
  const Json poorly = adjustment.value("poorly_determined", Json());
  if (is_table(poorly))
    out += object_table("statistics-poorly_determined",
                        fmt::format("POORLY DETERMINED UNKNOWNS: DETERMINACY BELOW {}",
                                    scientific(kPoorDeterminacy, 0, 0)),
                        poorly, links, {nullptr, {"unknown", "determinacy", "pivot_ratio"}});
  // The scheme and the geometry notes, and the poorly determined unknowns when there are none.
  Json rest = Json::object();
  for (const char* k : {"scheme", "geometry"})
    if (adjustment.contains(k)) rest[k] = adjustment.at(k);
  if (adjustment.contains("poorly_determined") && !is_table(poorly))
    rest["poorly_determined"] = poorly;
  if (!rest.empty()) out += member_tables("statistics", "Scheme and geometry", rest, links);
  return out;
}

// ------------------------------------------------------------------ section 2

// Section 2 as the listing prints it (write_allocation): the scheme, the parameters of each
// category and, leg by leg, the parameter number each category uses: the deck's allocation,
// the one the adjustment used, read and not recomputed.
std::string allocation_tables(const Deck& deck, const Json& allocation, Links& links) {
  std::string out = members("allocation", "Parameter allocation", allocation,
                            {"scheme", "source", "parameters"}, links);
  const bool by_scheme = deck.allocation_source != AllocationSource::Controls;
  const ObservationModel& model = observation_model(deck.options.model);
  out +=
      "<table id=\"allocation-categories\"><caption>Parameters per category</caption><thead><tr>"
      "<th scope=\"col\">CATEGORY</th><th scope=\"col\">TERM OF EQ. 3.2</th><th scope=\"col\">"
      "UNIT</th><th scope=\"col\">ALLOCATION (THESIS 4.3.1)</th><th scope=\"col\">PARAMETERS"
      "</th></tr></thead>\n<tbody>\n";
  for (int c = 0; c < kCategories; ++c) {
    const SystemParameterTerm& term = model.term(c);
    out += fmt::format(
        "<tr><th scope=\"row\">{}</th><td>{}</td><td>{}</td><td>{}</td><td class=\"n\">{}</td>"
        "</tr>\n",
        system_parameter_name(c), esc(term.meaning), esc(term.unit),
        esc(by_scheme ? allocation_letter_words(deck.scheme.letters[c]) : "BY *AL* RECORDS"),
        deck.allocation.count(c));
  }
  out += fmt::format(
      "<tr><th scope=\"row\" colspan=\"4\">ALL CATEGORIES</th><td class=\"n\">{}</td></tr>\n"
      "</tbody></table>\n",
      deck.allocation.total());

  const Network& network = deck.network;
  if (deck.allocation.leg_count() != network.legs.size()) return out;
  std::string rows;
  for (std::size_t i = 0; i < network.legs.size(); ++i) {
    const Leg& leg = network.legs[i];
    const CivilDate day = network.run_of(leg).day;
    rows += fmt::format(
        "<tr data-leg=\"{0}\"><td>{0}</td><td>{1}</td><td>{2:04}-{3:02}-{4:02}</td><td>{5}</td>",
        leg.number, leg.run, day.year, day.month, day.day, direction_letter(leg.direction));
    for (int c = 0; c < kCategories; ++c) {
      const std::optional<int> k = deck.allocation.parameter(i, c);
      rows += k ? fmt::format("<td>{}</td>", *k) : std::string("<td>-</td>");
    }
    rows += "</tr>\n";
  }
  std::string head =
      "<th scope=\"col\">LEG</th><th scope=\"col\">RUN</th><th scope=\"col\">DAY</th>"
      "<th scope=\"col\">DIR</th>";
  for (int c = 0; c < kCategories; ++c)
    head += fmt::format("<th scope=\"col\">{}</th>", system_parameter_name(c));
  out += fmt::format(
      "<details class=\"table\"{}><summary>Parameter number (within its category) used by each "
      "leg; - : category left out ({} rows)</summary>\n<table id=\"allocation-legs\" "
      "class=\"sortable\"><thead><tr>{}</tr></thead>\n<tbody>\n{}</tbody></table></details>\n",
      network.legs.size() <= kOpenRows ? " open" : "", network.legs.size(), head, rows);
  return out;
}

// ------------------------------------------------------------------ the summary

// The listing's summary lines (section 0): the label in columns 4-40, the text after it.
std::vector<std::string> summary_lines(const Deck& deck, const RunResults& r) {
  std::ostringstream text;
  {
    Listing listing(text, {deck.title, 0}, 1000000);
    write_quality_summary(listing, summarize_quality(deck, r));
  }
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text.str());
  int n = 0;
  while (std::getline(in, line))
    if (++n > Listing::kHeadingLines) lines.push_back(line);
  return lines;
}

// "SECTION 13" -> a link to it, "LINE 298" -> a link to the reading's row when the page has one.
std::string linked(std::string_view text, const Links& links,
                   const std::map<Section, std::string>& skipped) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    bool done = false;
    for (const std::string_view word : {std::string_view("SECTION "), std::string_view("LINE ")}) {
      if (text.substr(i, word.size()) != word) continue;
      std::size_t j = i + word.size();
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      if (j == i + word.size() || j - i - word.size() > 9) continue;
      const int n = std::stoi(std::string(text.substr(i + word.size(), j - i - word.size())));
      const bool section = word.front() == 'S';
      const bool target = section ? n >= 0 && n <= 16 && !skipped.count(static_cast<Section>(n))
                                  : links.line_ids.count(n) > 0;
      const std::string words = esc(text.substr(i, j - i));
      out += target
                 ? fmt::format("<a href=\"#{}-{}\">{}</a>", section ? "section" : "line", n, words)
                 : words;
      i = j;
      done = true;
      break;
    }
    if (!done) out += esc(text.substr(i++, 1));
  }
  return out;
}

std::string summary_section(const Deck& deck, const RunResults& results, const Links& links,
                            const std::map<Section, std::string>& skipped) {
  std::string rows;
  std::string intro;
  for (const std::string& line : summary_lines(deck, results)) {
    if (trimmed(line).empty()) continue;
    const bool labelled = line.size() > 40 && line.compare(0, 3, "   ") == 0 && line[3] != ' ';
    if (line.compare(0, 2, " W") == 0 || (line.size() > 1 && line[1] != ' ')) {
      intro += linked(trimmed(line), links, skipped);
      continue;
    }
    if (labelled)
      rows += fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n",
                          esc(trimmed(line.substr(3, 37))),
                          linked(trimmed(line.substr(40)), links, skipped));
    else
      rows += fmt::format("<tr><th scope=\"row\"></th><td>{}</td></tr>\n",
                          linked(trimmed(line), links, skipped));
  }
  return fmt::format(
      "<section id=\"summary\"><h2>0. Summary</h2>\n<p>{}</p>\n<table class=\"summary\">"
      "<thead><tr><th scope=\"col\">ITEM</th><th scope=\"col\">RESULT</th></tr></thead>\n"
      "<tbody>\n{}</tbody></table>\n</section>\n",
      intro, rows);
}

// ------------------------------------------------------------------ the map

std::string svg_number(double v) {
  return fmt::format("{:.1f}", v);
}

// A 1, 2 or 5 times a power of ten not above `limit`.
double nice_length(double limit) {
  const double decade = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= limit) return step * decade;
  return decade;
}

std::string length_words(double metres) {
  return metres >= 1000.0 ? fmt::format("{:g} km", metres / 1000.0) : fmt::format("{:g} m", metres);
}

struct Colour {
  Direction direction;
  const char* words;
  const char* colour;
};
constexpr std::array<Colour, 4> kLegColours{{{Direction::North, "north", "#0072B2"},
                                             {Direction::South, "south", "#56B4E9"},
                                             {Direction::East, "east", "#009E73"},
                                             {Direction::West, "west", "#E69F00"}}};

std::string network_svg(const NetworkMap& map) {
  if (map.stations.empty()) return "<p>No stations to draw.</p>\n";
  // The local plane of the network figure: metres east and north of the first station.
  const AdjustedStation& origin = map.stations.front().adjusted;
  const MetresPerRadian metres = map.ellipsoid.metres_per_radian(origin.latitude);
  std::vector<std::array<double, 2>> at;
  for (const MapStation& s : map.stations)
    at.push_back({longitude_difference(s.adjusted.longitude, origin.longitude) * metres.longitude,
                  (s.adjusted.latitude - origin.latitude) * metres.latitude});
  double west = at.front()[0], east = west, south = at.front()[1], north = south;
  for (const auto& [x, y] : at) {
    west = std::min(west, x);
    east = std::max(east, x);
    south = std::min(south, y);
    north = std::max(north, y);
  }
  const double extent = std::max({east - west, north - south, 1.0});
  constexpr double kWidth = 960.0, kMargin = 50.0, kLegend = 150.0, kColumn = 230.0;
  constexpr double kMinWidth = 2 * kMargin + 4 * kColumn;  // the legend's four columns
  const double scale = (kWidth - 2 * kMargin) / extent;    // pixels per metre
  const double width = (east - west) * scale + 2 * kMargin;
  const double height = (north - south) * scale + 2 * kMargin + kLegend;
  const auto px = [&](const std::array<double, 2>& p) {
    return std::array<double, 2>{kMargin + (p[0] - west) * scale, kMargin + (north - p[1]) * scale};
  };
  const double factor = map_ellipse_factor(map);
  const double apart = 0.004 * extent;

  std::string out = fmt::format(
      "<svg id=\"network-map\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {} {}\" "
      "role=\"img\" aria-labelledby=\"map-title\">\n<title id=\"map-title\">The network: {} "
      "stations, {} legs; {} ellipses magnified {:g} times</title>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      svg_number(std::max(width, kMinWidth)), svg_number(height), map.stations.size(),
      map.legs.size(), level_words(map.ellipses), factor);

  out += "<g class=\"legs\" fill=\"none\" stroke-width=\"1.5\">\n";
  for (const MapLeg& leg : map.legs) {
    if (leg.stations.size() < 2) continue;
    const auto colour = std::find_if(kLegColours.begin(), kLegColours.end(),
                                     [&](const Colour& c) { return c.direction == leg.direction; });
    const Colour& colour_of = colour == kLegColours.end() ? kLegColours.front() : *colour;
    // Set apart across the direction of travel, as the network figure does, so that both legs of
    // a double run show.
    const double ox = leg.direction == Direction::North   ? apart
                      : leg.direction == Direction::South ? -apart
                                                          : 0.0;
    const double oy = leg.direction == Direction::East   ? apart
                      : leg.direction == Direction::West ? -apart
                                                         : 0.0;
    std::string points;
    for (const std::size_t s : leg.stations) {
      const auto p = px({at[s][0] + ox, at[s][1] + oy});
      points += svg_number(p[0]) + "," + svg_number(p[1]) + " ";
    }
    points.pop_back();
    out += fmt::format(
        "<polyline class=\"leg-{}\" stroke=\"{}\" points=\"{}\"><title>leg {}, run {}, "
        "travelling {}</title></polyline>\n",
        colour_of.words, colour_of.colour, points, leg.number, leg.run, colour_of.words);
  }
  out += "</g>\n";

  out += "<g class=\"ellipses\" fill=\"none\" stroke=\"#7f3f98\" stroke-width=\"1\">\n";
  for (std::size_t i = 0; i < map.stations.size(); ++i) {
    const ErrorEllipse& e = map.stations[i].quality.confidence;
    if (!(e.semi_major > 0.0)) continue;
    const auto p = px(at[i]);
    // SVG's x axis points east; a rotation is clockwise on the screen, as an azimuth is.
    out += fmt::format(
        "<ellipse cx=\"{0}\" cy=\"{1}\" rx=\"{2:.2f}\" ry=\"{3:.2f}\" "
        "transform=\"rotate({4:.2f} {0} {1})\"/>\n",
        svg_number(p[0]), svg_number(p[1]), e.semi_major * factor * scale,
        e.semi_minor * factor * scale, e.azimuth_degrees() - 90.0);
  }
  out += "</g>\n";

  out += "<g class=\"stations\">\n";
  for (std::size_t i = 0; i < map.stations.size(); ++i) {
    const MapStation& s = map.stations[i];
    const AdjustedStation& a = s.adjusted;
    const auto p = px(at[i]);
    const std::string x = svg_number(p[0]), y = svg_number(p[1]);
    std::string title = fmt::format(
        "{} {} ({}): SD north {:.4f} m, east {:.4f} m, up {:.4f} m; {} ellipse {:.4f} m by "
        "{:.4f} m at {:.1f}\u00b0",
        a.ssn, a.name.empty() ? std::string("new point") : a.name, role_name(s.role), a.sd_north,
        a.sd_east, a.sd_up, level_words(map.ellipses), s.quality.confidence.semi_major,
        s.quality.confidence.semi_minor, s.quality.confidence.azimuth_degrees());
    for (const MapSuspect& suspect : s.suspects)
      title += fmt::format("; SUSPECT reading, deck line {} (leg {}), T(q=3) {:.3f} > {:.3f}",
                           suspect.deck_line, suspect.leg, suspect.statistic, suspect.critical);
    for (const std::string& w : s.warnings) title += "; WARNING: " + w;
    out += fmt::format("<a href=\"#station-{}\" class=\"station {}{}{}\" data-ssn=\"{}\">", a.ssn,
                       role_name(s.role), s.suspects.empty() ? "" : " suspect",
                       s.warnings.empty() ? "" : " warned", a.ssn);
    out += "<title>" + esc(title) + "</title>";
    if (!s.suspects.empty())
      out += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"11\" fill=\"none\" stroke=\"#d7191c\" "
          "stroke-width=\"3\"/>",
          x, y);
    if (!s.warnings.empty())
      out += fmt::format(
          "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"16\" height=\"16\" fill=\"none\" "
          "stroke=\"#fdae61\" stroke-width=\"2.5\" transform=\"rotate(45 {} {})\"/>",
          p[0] - 8, p[1] - 8, x, y);
    if (s.role == StationRole::Held)
      out += fmt::format(
          "<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"#000000\"/>", p[0],
          p[1] - 6, p[0] - 5.5, p[1] + 4, p[0] + 5.5, p[1] + 4);
    else if (s.role == StationRole::Known)
      out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#000000\"/>", x, y);
    else
      out += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"#ffffff\" stroke=\"#000000\"/>", x, y);
    out += "</a>\n";
  }
  out += "</g>\n";
  if (map.stations.size() <= 200) {
    out += "<g class=\"labels\" font-size=\"10\" fill=\"#333333\">\n";
    for (std::size_t i = 0; i < map.stations.size(); ++i) {
      const auto p = px(at[i]);
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", p[0] + 6, p[1] - 6,
                         map.stations[i].adjusted.ssn);
    }
    out += "</g>\n";
  }

  // North arrow (the plane's north is up) and scale bar.
  const double ax = std::max(width, kMinWidth) - 30.0;
  out += fmt::format(
      "<g class=\"north-arrow\"><title>north</title><polygon points=\"{0:.1f},12 {1:.1f},42 "
      "{0:.1f},34 {2:.1f},42\" fill=\"#000000\"/><text x=\"{0:.1f}\" y=\"56\" "
      "text-anchor=\"middle\" font-size=\"13\">N</text></g>\n",
      ax, ax - 8, ax + 8);
  const double bar = nice_length(extent / 4.0);
  const double legend_y = height - kLegend + 20.0;
  out += fmt::format(
      "<g class=\"scale-bar\"><title>scale bar: {0}</title><rect x=\"{1}\" y=\"{2:.1f}\" "
      "width=\"{3:.1f}\" height=\"6\" fill=\"#000000\"/><text x=\"{1}\" y=\"{4:.1f}\" "
      "font-size=\"12\">0</text><text x=\"{5:.1f}\" y=\"{4:.1f}\" font-size=\"12\" "
      "text-anchor=\"end\">{0}</text></g>\n",
      length_words(bar), svg_number(kMargin), legend_y, bar * scale, legend_y + 20,
      kMargin + bar * scale);

  // The legend.
  double ly = legend_y + 45.0;
  out += "<g class=\"legend\" font-size=\"12\">\n";
  double lx = kMargin;
  for (const Colour& c : kLegColours) {
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
        "stroke-width=\"2\"/><text x=\"{4:.1f}\" y=\"{5:.1f}\">legs travelling {6}</text>\n",
        lx, ly, lx + 24, c.colour, lx + 30, ly + 4, c.words);
    lx += kColumn;
  }
  ly += 24;
  out += fmt::format(
      "<polygon points=\"{0:.1f},{1:.1f} {2:.1f},{3:.1f} {4:.1f},{3:.1f}\" fill=\"#000000\"/>"
      "<text x=\"{5:.1f}\" y=\"{6:.1f}\">held station</text>\n"
      "<circle cx=\"{7:.1f}\" cy=\"{8:.1f}\" r=\"3.5\" fill=\"#000000\"/><text x=\"{9:.1f}\" "
      "y=\"{6:.1f}\">known station</text>\n<circle cx=\"{10:.1f}\" cy=\"{8:.1f}\" r=\"3.5\" "
      "fill=\"#ffffff\" stroke=\"#000000\"/><text x=\"{11:.1f}\" y=\"{6:.1f}\">new point</text>\n",
      kMargin + 12, ly - 6, kMargin + 6.5, ly + 4, kMargin + 17.5, kMargin + 30, ly + 4,
      kMargin + kColumn + 12, ly, kMargin + kColumn + 30, kMargin + 2 * kColumn + 12,
      kMargin + 2 * kColumn + 30);
  ly += 24;
  out += fmt::format(
      "<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"8\" fill=\"none\" stroke=\"#d7191c\" "
      "stroke-width=\"3\"/><text x=\"{2:.1f}\" y=\"{3:.1f}\">suspect reading (section 13)</text>"
      "\n<rect x=\"{4:.1f}\" y=\"{5:.1f}\" width=\"12\" height=\"12\" fill=\"none\" "
      "stroke=\"#fdae61\" stroke-width=\"2.5\" transform=\"rotate(45 {6:.1f} {1:.1f})\"/>"
      "<text x=\"{7:.1f}\" y=\"{3:.1f}\">warning (section 1)</text>\n"
      "<ellipse cx=\"{8:.1f}\" cy=\"{1:.1f}\" rx=\"12\" ry=\"6\" fill=\"none\" stroke=\"#7f3f98\"/>"
      "<text x=\"{9:.1f}\" y=\"{3:.1f}\">{11} error ellipse, magnified {10:g} times</text>\n",
      kMargin + 12, ly, kMargin + 30, ly + 4, kMargin + kColumn + 6, ly - 6, kMargin + kColumn + 12,
      kMargin + kColumn + 30, kMargin + 2 * kColumn + 12, kMargin + 2 * kColumn + 30, factor,
      level_words(map.ellipses));
  out += "</g>\n</svg>\n";
  return out;
}

// ------------------------------------------------------------------ rows with ids

std::string station_row(const Json& row, Links&) {
  const int ssn = row.at("ssn").get<int>();
  return fmt::format(" id=\"station-{0}\" data-ssn=\"{0}\"", ssn);
}

// The first row of each deck line gets its id (a reading's three components share one line).
std::string reading_row(const Json& row, Links& links) {
  const auto it = row.find("deck_line");
  if (it == row.end() || !it->is_number_integer()) return {};
  const int line = it->get<int>();
  if (!links.line_ids.count(line) || !links.line_rows.insert(line).second) return {};
  return fmt::format(" id=\"line-{}\"", line);
}

// ------------------------------------------------------------------ the page

constexpr std::string_view kStyle = R"(
:root { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 14px; color: #111; }
body { margin: 0 auto; max-width: 1240px; padding: 0 20px 40px; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; border-bottom: 2px solid #333; margin-top: 2em; }
nav ol { columns: 3; font-size: 0.95em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-variant-numeric: tabular-nums; }
caption { text-align: left; font-weight: bold; padding: 0.3em 0; }
th, td { border: 1px solid #bbb; padding: 2px 6px; vertical-align: top; }
thead th { background: #e8e8e8; position: sticky; top: 0; }
th[scope=row] { text-align: left; background: #f4f4f4; font-weight: normal; }
td.n, td[data-v] { text-align: right; white-space: nowrap; }
tbody tr:nth-child(even) { background: #fafafa; }
tr:target, tr:target td { background: #ffe08a; }
details.table > summary { cursor: pointer; font-weight: bold; margin: 0.6em 0 0.2em; }
.scroll { overflow-x: auto; }
#network-map { width: 100%; height: auto; max-height: 70vh; border: 1px solid #ccc; box-sizing: border-box; }
#network-map a.station:hover circle, #network-map a.station:hover polygon { fill: #d7191c; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
.meta { color: #444; }
@media print {
  @page { margin: 12mm; }
  :root { font-size: 9pt; }
  body { max-width: none; padding: 0; }
  nav, .noprint { display: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  table { break-inside: auto; }
  tr, th, td { break-inside: avoid; page-break-inside: avoid; }
  thead { display: table-header-group; }
  /* A wide table (section 14 has 17 columns) fits the width of A4 and letter in smaller type
     and with less padding: the paper cuts what runs past its edge. */
  th, td { padding: 1px 3px; }
  table:has(thead th:nth-child(10)) { font-size: 7.5pt; }
  table:has(thead th:nth-child(14)) { font-size: 6.5pt; }
  thead th { position: static; }
  details > summary { list-style: none; }
  details::details-content { content-visibility: visible; display: contents; }
  .scroll { overflow: visible; }
  #network-map { break-inside: avoid; max-height: 250mm; }
}
)";

// Sorting by a heading, and opening every collapsed table before printing. Nothing else: the
// page reads the same without it.
constexpr std::string_view kScript = R"(
(function () {
  "use strict";
  function key(cell) {
    var span = cell.hasAttribute("data-v") ? cell : cell.querySelector("[data-v]");
    var text = span ? span.getAttribute("data-v") : cell.textContent.replace(/^1:|,/g, "");
    var number = parseFloat(text);
    return isNaN(number) ? cell.textContent : number;
  }
  document.querySelectorAll("table.sortable thead th").forEach(function (th, index) {
    th.title = "sort by this column";
    th.style.cursor = "pointer";
    th.addEventListener("click", function () {
      var column = Array.prototype.indexOf.call(th.parentNode.children, th);
      var body = th.closest("table").tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      var down = th.getAttribute("data-sorted") === "up";
      rows.sort(function (a, b) {
        var x = key(a.cells[column]), y = key(b.cells[column]);
        var order = x < y ? -1 : x > y ? 1 : 0;
        return down ? -order : order;
      });
      th.setAttribute("data-sorted", down ? "down" : "up");
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
  window.addEventListener("beforeprint", function () {
    document.querySelectorAll("details").forEach(function (d) { d.open = true; });
  });
  function reveal() {
    var target = location.hash && document.getElementById(location.hash.slice(1));
    if (!target) return;
    var d = target.closest("details");
    while (d) { d.open = true; d = d.parentElement && d.parentElement.closest("details"); }
    target.scrollIntoView();
  }
  window.addEventListener("hashchange", reveal);
  reveal();
})();
)";

std::string section_start(Section s) {
  const int n = static_cast<int>(s);
  std::string title(section_title(s));
  return fmt::format("<section id=\"section-{0}\"><h2>{0}. {1}</h2>\n", n, esc(title));
}

std::string image_data(std::string_view svg) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < svg.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(svg[i]) << 16) |
                       (static_cast<unsigned char>(svg[i + 1]) << 8) |
                       static_cast<unsigned char>(svg[i + 2]);
    out +=
        {kDigits[(v >> 18) & 63], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], kDigits[v & 63]};
  }
  if (i + 1 == svg.size()) {
    const unsigned v = static_cast<unsigned char>(svg[i]) << 16;
    out += {kDigits[(v >> 18) & 63], kDigits[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == svg.size()) {
    const unsigned v =
        (static_cast<unsigned char>(svg[i]) << 16) | (static_cast<unsigned char>(svg[i + 1]) << 8);
    out += {kDigits[(v >> 18) & 63], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], '='};
  }
  return "data:image/svg+xml;base64," + out;
}

}  // namespace

double map_ellipse_factor(const NetworkMap& map) {
  if (map.stations.empty()) return 1.0;
  double west = map.stations.front().adjusted.longitude, east = west;
  double south = map.stations.front().adjusted.latitude, north = south;
  double largest = 0.0;
  for (const MapStation& s : map.stations) {
    west = std::min(west, s.adjusted.longitude);
    east = std::max(east, s.adjusted.longitude);
    south = std::min(south, s.adjusted.latitude);
    north = std::max(north, s.adjusted.latitude);
    largest = std::max(largest, s.quality.confidence.semi_major);
  }
  const MetresPerRadian metres = map.ellipsoid.metres_per_radian((south + north) / 2);
  const double extent = std::max({longitude_difference(east, west) * metres.longitude,
                                  (north - south) * metres.latitude, 1.0});
  return nice_magnification(largest, 0.04 * extent);
}

std::string html_report(const Deck& deck, const RunResults& results, const HtmlContext& context) {
  const Json document = results_json(deck, results, context.print_times);
  const Json& adjustment = document.at("adjustments").at(0);
  const auto& skipped = context.skipped;
  const auto printed = [&](Section s) { return !skipped.count(s); };

  Links links;
  for (const MapStation& s : results.network.stations) links.station_ids.insert(s.adjusted.ssn);
  // Reading rows: section 14's, one per reading; without it, section 8's first row of the line.
  const bool reliability_rows =
      printed(Section::Reliability) && is_table(adjustment.value("reliability", Json()));
  const Json& reading_rows = reliability_rows ? adjustment.at("reliability")
                                              : adjustment.value("residuals", Json::array());
  if (reliability_rows || printed(Section::Residuals))
    for (const Json& row : reading_rows)
      if (row.contains("deck_line") && row.at("deck_line").is_number_integer())
        links.line_ids.insert(row.at("deck_line").get<int>());

  std::string body;
  body += summary_section(deck, results, links, skipped);
  body += "<section id=\"map\"><h2>Network map</h2>\n<div class=\"scroll\">" +
          network_svg(results.network) +
          "</div>\n<p class=\"meta\">North is up; the plane is the first station's (east and "
          "north by the radii M and N cos \u03c6 there). Hover a station for its SSN, name and "
          "standard deviations; a click goes to its row in section 6.</p></section>\n";

  std::string nav =
      "<nav><h2>Contents</h2><ol start=\"0\"><li><a href=\"#summary\">Summary</a>, <a "
      "href=\"#map\">network map</a></li>";
  for (int n = 1; n <= 16; ++n) {
    const auto s = static_cast<Section>(n);
    if (printed(s))
      nav += fmt::format("<li value=\"{0}\"><a href=\"#section-{0}\">{1}</a></li>", n,
                         esc(std::string(section_title(s))));
  }
  if (!context.figures.empty()) nav += "<li><a href=\"#figures\">Figures</a></li>";
  nav += "</ol></nav>\n";

  const auto section = [&](Section s, const std::string& content) {
    if (!printed(s)) return;
    body += section_start(s) + content + "</section>\n";
  };
  const Json empty = Json::object();

  section(Section::DeckSummary, member_tables("deck", "The deck", document.at("deck"), links) +
                                    members("checks", "Checks before the adjustment", adjustment,
                                            {"closures", "run_comparisons"}, links) +
                                    members("warnings", "Warnings", document,
                                            {"warnings", "unobserved_stations"}, links));
  section(Section::ParameterAllocation,
          allocation_tables(deck, document.at("deck").value("allocation", empty), links));
  section(Section::Reordering, ordering_tables(adjustment.value("ordering", empty), links));
  section(
      Section::Iterations,
      members("iterations", "Iterations", adjustment, {"converged", "iterations"}, links) +
          (is_table(adjustment.value("iteration_log", Json()))
               ? object_table("iteration-log", "Iterations", adjustment.at("iteration_log"), links)
               : std::string()));
  section(Section::Statistics, statistics_tables(adjustment, links));
  {
    std::string positions;
    if (is_table(adjustment.value("stations", Json())))
      positions += object_table("stations", "Adjusted positions", adjustment.at("stations"), links,
                                {station_row});
    positions += members("positions", "Error ellipses", adjustment, {"error_ellipses"}, links);
    section(Section::AdjustedPositions, positions);
  }
  section(Section::SystemParameters,
          members("parameters", "System parameters", adjustment, {"parameters"}, links));
  section(Section::Residuals,
          is_table(adjustment.value("residuals", Json()))
              ? object_table("residuals", "Residuals", adjustment.at("residuals"), links,
                             {reliability_rows ? nullptr : reading_row})
              : std::string());
  section(Section::LengthAccuracies,
          members("accuracy", "Length relative accuracies", adjustment,
                  {"min_ratio_propagated", "min_ratio_shift", "min_ratio_propagated_posterior",
                   "min_propagated_line", "min_shift_line", "fgcc_class",
                   "length_relative_accuracies", "relative_ellipses"},
                  links));
  section(Section::Correlations, members("correlations", "Correlations of the system parameters",
                                         adjustment, {"correlations"}, links));
  section(Section::Study, members("study", "Allocation study", document, {"study"}, links) +
                              members("search", "Allocation search", document, {"search"}, links));
  section(Section::VarianceComponents, members("variance-components", "Variance components",
                                               adjustment, {"variance_components"}, links));
  section(Section::BlunderDetection,
          member_tables("blunders", "Blunder detection at the reading",
                        adjustment.value("blunder_detection", empty), links));
  if (printed(Section::Reliability)) {
    std::string content =
        members("external", "External reliability", adjustment, {"external_reliability"}, links);
    if (reliability_rows)
      content += object_table("reliability", "Reliability of the readings",
                              adjustment.at("reliability"), links, {reading_row});
    section(Section::Reliability, content);
  }
  section(Section::SurveyPlan, members("plan", "Survey plan", document, {"plan"}, links));
  {
    std::string end =
        "<table id=\"not-printed\"><caption>Sections not printed</caption><thead><tr>"
        "<th scope=\"col\">SECTION</th><th scope=\"col\">WHY</th></tr></thead>"
        "<tbody>\n";
    for (const auto& [s, why] : skipped)
      end += fmt::format("<tr><td class=\"n\">{}</td><td>{}: {}</td></tr>\n", static_cast<int>(s),
                         esc(std::string(section_title(s))), esc(why));
    if (skipped.empty()) end += "<tr><td></td><td>none</td></tr>\n";
    end += "</tbody></table>\n";
    for (const std::string& note : context.notes) end += "<p>" + esc(note) + "</p>\n";
    end += fmt::format("<p>Adjustments run: {}.</p>\n", results.adjustments());
    section(Section::End, end);
  }

  if (!context.figures.empty()) {
    body += "<section id=\"figures\"><h2>Figures (--plots)</h2>\n";
    for (const HtmlFigure& f : context.figures)
      body +=
          fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                      image_data(f.svg), esc(f.caption), esc(f.caption));
    body += "</section>\n";
  }

  const std::string title = deck.title.empty() ? std::string("inertc") : deck.title;
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"inertc {}\">\n<title>{} \u2013 inertc</title>\n"
      "<style>{}</style>\n</head>\n<body>\n<header><h1>{}</h1>\n<p class=\"meta\">inertc {}, "
      "scheme {}, {} UTC. The printed listing is the record; this page shows the same results "
      "(every number in full in the JSON and in each cell's data-v).</p></header>\n{}{}"
      "<script>{}</script>\n</body>\n</html>\n",
      kVersion, esc(title), kStyle, esc(title), kVersion, esc(results.network.scheme),
      esc(utc_date_time(context.utc_seconds).substr(0, 19)), nav, body, kScript);
}

}  // namespace inertc
