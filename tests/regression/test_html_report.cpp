// The HTML page (html_report.hpp) read back with a real HTML parser, libxml2's: every number
// of sections 5, 6 and 13 is the JSON's, cell by cell; the summary links the planted blunder's
// deck line to the reading's row; one station row per station; the map draws every station.
#include <libxml/HTMLparser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/deck_reader.hpp"
#include "inertc/deck/observation_model.hpp"
#include "inertc/quality/reading_tests.hpp"
#include "inertc/report/html_report.hpp"
#include "inertc/report/json_writer.hpp"
#include "inertc/report/listing.hpp"
#include "inertc/results/run_results.hpp"
#include "support/run_in_process.hpp"
#include "support/run_process.hpp"
#include "support/truth_decks.hpp"

using namespace inertc;
using namespace inertc::test;

namespace {

struct Page {
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc{nullptr, xmlFreeDoc};
  explicit Page(const std::string& html)
      : doc(htmlReadMemory(
                html.data(), static_cast<int>(html.size()), "page.html", "UTF-8",
                HTML_PARSE_NOERROR | HTML_PARSE_NOWARNING | HTML_PARSE_NONET | HTML_PARSE_NOBLANKS),
            xmlFreeDoc) {}
};

std::string name(const xmlNode* n) {
  return n && n->name ? reinterpret_cast<const char*>(n->name) : "";
}

std::string attribute(const xmlNode* n, const char* key) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(key));
  if (!v) return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

bool has_attribute(const xmlNode* n, const char* key) {
  return xmlHasProp(n, reinterpret_cast<const xmlChar*>(key)) != nullptr;
}

std::string text(const xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return s;
}

void walk(xmlNode* n, const std::function<void(xmlNode*)>& visit) {
  for (; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE) visit(n);
    walk(n->children, visit);
  }
}

std::vector<xmlNode*> elements(xmlNode* root, const std::string& tag) {
  std::vector<xmlNode*> found;
  walk(root ? root->children : nullptr, [&](xmlNode* n) {
    if (name(n) == tag) found.push_back(n);
  });
  return found;
}

xmlNode* by_id(xmlDoc* doc, const std::string& id) {
  xmlNode* found = nullptr;
  walk(xmlDocGetRootElement(doc), [&](xmlNode* n) {
    if (!found && attribute(n, "id") == id) found = n;
  });
  return found;
}

std::vector<xmlNode*> children(xmlNode* n, const std::string& tag) {
  std::vector<xmlNode*> out;
  for (xmlNode* c = n ? n->children : nullptr; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && name(c) == tag) out.push_back(c);
  return out;
}

// The JSON's numbers under `v`, in order.
void numbers(const nlohmann::ordered_json& v, std::vector<double>& out) {
  if (v.is_number()) out.push_back(v.get<double>());
  if (v.is_structured())
    for (const auto& e : v) numbers(e, out);
}

struct Tally {
  std::size_t numbers = 0;  // numbers of the JSON found equal in the page
};

// A cell against the JSON's value: a number in full in data-v (or as an integer's text), a
// string as its text, null as a dash, a boolean as yes/no, an array of numbers in order.
void check_cell(xmlNode* td, const nlohmann::ordered_json& v, const std::string& where,
                Tally& tally) {
  INFO(where << ": " << text(td) << " against " << v.dump());
  std::vector<xmlNode*> spans;
  if (has_attribute(td, "data-v"))
    spans.push_back(td);
  else
    walk(td->children, [&](xmlNode* n) {
      if (has_attribute(n, "data-v")) spans.push_back(n);
    });
  if (v.is_null()) {
    CHECK(text(td) == "\u2013");
  } else if (v.is_boolean()) {
    CHECK(text(td) == (v.get<bool>() ? "yes" : "no"));
  } else if (v.is_string()) {
    CHECK(text(td) == v.get<std::string>());
  } else if (v.is_number_integer() || v.is_number_unsigned()) {
    CHECK(text(td) == v.dump());
    ++tally.numbers;
  } else if (v.is_number()) {
    REQUIRE(spans.size() == 1);
    CHECK(std::stod(attribute(spans.front(), "data-v")) == v.get<double>());
    CHECK(!text(spans.front()).empty());
    ++tally.numbers;
  } else if (v.is_array() && v.empty()) {
    CHECK(text(td) == "none");
  } else if (v.is_array()) {
    std::vector<double> expected;
    numbers(v, expected);
    if (spans.empty()) {  // integers: their text, blank-separated
      std::string words;
      for (const double e : expected) {
        if (!words.empty()) words += ' ';
        words += std::to_string(std::llround(e));
      }
      CHECK(text(td) == words);
    } else {
      REQUIRE(spans.size() == expected.size());
      for (std::size_t i = 0; i < spans.size(); ++i)
        CHECK(std::stod(attribute(spans[i], "data-v")) == expected[i]);
    }
    tally.numbers += expected.size();
  } else {
    FAIL_CHECK("a cell for an object: " << v.dump());
  }
}

// "a.b" -> v["a"]["b"].
const nlohmann::ordered_json& member(const nlohmann::ordered_json& v, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return v.at(key);
  return v.at(key.substr(0, dot)).at(key.substr(dot + 1));
}

bool has_member(const nlohmann::ordered_json& v, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return v.contains(key);
  return v.contains(key.substr(0, dot)) && v.at(key.substr(0, dot)).contains(key.substr(dot + 1));
}

xmlNode* tbody(xmlNode* table) {
  const auto b = children(table, "tbody");
  REQUIRE(b.size() == 1);
  return b.front();
}

// A table of the page against the JSON it shows: rows of an array (columns named by data-k), or
// the members of an object (rows named by data-k).
void check_table(xmlNode* table, const nlohmann::ordered_json& source, Tally& tally) {
  const std::string id = attribute(table, "id");
  if (source.is_array()) {
    std::vector<std::string> keys;
    for (xmlNode* th : elements(children(table, "thead").at(0), "th"))
      keys.push_back(attribute(th, "data-k"));
    const auto rows = children(tbody(table), "tr");
    REQUIRE(rows.size() == source.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto cells = children(rows[r], "td");
      REQUIRE(cells.size() == keys.size());
      for (std::size_t c = 0; c < keys.size(); ++c) {
        if (keys[c].empty()) continue;  // a column of the listing's words (TAKEN), no member
        if (!has_member(source[r], keys[c])) {
          // A member this row lacks (a coordinate's unknown_id has no category): an empty cell.
          CHECK(text(cells[c]).empty());
          continue;
        }
        check_cell(cells[c], member(source[r], keys[c]),
                   id + " row " + std::to_string(r) + " " + keys[c], tally);
      }
    }
  } else {
    for (xmlNode* tr : children(tbody(table), "tr")) {
      const std::string key = attribute(tr, "data-k");
      const auto cells = children(tr, "td");
      // A row of several members (section 3's PROFILE: before, after, Banker's): each cell
      // names its own; a cell that names none holds the listing's words for them (REDUCTION).
      if (std::any_of(cells.begin(), cells.end(),
                      [](xmlNode* td) { return has_attribute(td, "data-k"); })) {
        for (xmlNode* td : cells)
          if (has_attribute(td, "data-k"))
            check_cell(td, member(source, attribute(td, "data-k")),
                       id + " " + attribute(td, "data-k"), tally);
        continue;
      }
      REQUIRE(cells.size() == 1);
      check_cell(cells.front(), member(source, key), id + " " + key, tally);
    }
  }
}

// The JSON behind a table's id: "<prefix>-<member>-<member>...", the prefix naming its part. A
// part that names no object or array of the JSON names a table of the listing's layout
// ("statistics-observations", "ordering-measures"): its rows' data-k are members of the JSON
// reached before it.
const nlohmann::ordered_json& table_source(
    const std::string& id, const std::map<std::string, const nlohmann::ordered_json*>& prefixes) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dash; (dash = id.find('-', start)) != std::string::npos; start = dash + 1)
    parts.push_back(id.substr(start, dash - start));
  parts.push_back(id.substr(start));
  const auto base = prefixes.find(parts.front());
  REQUIRE(base != prefixes.end());
  const nlohmann::ordered_json* v = base->second;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (!v->is_object() || !v->contains(parts[i]) || !v->at(parts[i]).is_structured()) break;
    v = &v->at(parts[i]);
  }
  return *v;
}

// The deck of data/arizona.dat with 15 m north added to the third reading of the seventh leg
// (as the calibration of the blunder tests does): its line is the one the page must name.
struct Planted {
  Deck deck;
  int line = 0;
  int ssn = 0;
};

Planted planted_deck() {
  Planted p{read_deck(arizona_text())};
  Reading& reading = p.deck.network.legs[6].readings[2];
  reading.latitude += 15.0 / reading_metres_per_unit(p.deck, reading)[0];
  p.line = reading.line;
  p.ssn = reading.ssn;
  return p;
}

}  // namespace

TEST_CASE("Every number of the HTML page's sections 3, 5, 6 and 13 is the JSON's",
          "[html][regression]") {
  const Planted planted = planted_deck();
  const RunResults results = compute_results(planted.deck);
  const std::string html = html_report(planted.deck, results, {0, false, {}, {}, {}});
  const nlohmann::ordered_json document = results_json(planted.deck, results, false);
  const nlohmann::ordered_json& adjustment = document.at("adjustments").at(0);
  Page page(html);
  REQUIRE(page.doc);

  const std::map<int, std::pair<std::map<std::string, const nlohmann::ordered_json*>,
                                std::vector<const char*>>>
      sections{{3, {{{"ordering", &adjustment.at("ordering")}}, {"ordering"}}},
               {5,
                {{{"statistics", &adjustment}},
                 {"observations", "observation_counts", "unknowns", "unknown_counts",
                  "degrees_of_freedom", "vtpv", "a_priori_variance", "variance_of_unit_weight",
                  "chi_square", "poorly_determined", "geometry"}}},
               {6,
                {{{"stations", &adjustment.at("stations")}, {"positions", &adjustment}},
                 {"stations", "error_ellipses"}}},
               {13, {{{"blunders", &adjustment.at("blunder_detection")}}, {"blunder_detection"}}}};
  for (const auto& [number, what] : sections) {
    const auto& [prefixes, json_members] = what;
    xmlNode* section = by_id(page.doc.get(), "section-" + std::to_string(number));
    REQUIRE(section);
    CHECK(name(section) == "section");
    Tally tally;
    const auto tables = elements(section, "table");
    CHECK(!tables.empty());
    for (xmlNode* table : tables)
      check_table(table, table_source(attribute(table, "id"), prefixes), tally);
    // Every number of those JSON members was found in a cell.
    std::vector<double> expected;
    for (const char* m : json_members) numbers(adjustment.at(m), expected);
    INFO("section " << number);
    CHECK(tally.numbers == expected.size());
    CHECK(tally.numbers > 15);
  }

  // The planted reading: the summary names its line and links it to the row of section 14.
  xmlNode* summary = by_id(page.doc.get(), "summary");
  REQUIRE(summary);
  const std::string target = "#line-" + std::to_string(planted.line);
  bool linked = false;
  for (xmlNode* a : elements(summary, "a"))
    linked = linked ||
             (attribute(a, "href") == target && text(a) == "LINE " + std::to_string(planted.line));
  CHECK(linked);
  xmlNode* row = by_id(page.doc.get(), "line-" + std::to_string(planted.line));
  REQUIRE(row);
  CHECK(name(row) == "tr");
  CHECK(text(children(row, "td").at(0)) == std::to_string(planted.line));

  // One station row per station of the deck, in section 6, and each drawn on the map.
  std::size_t station_rows = 0;
  walk(xmlDocGetRootElement(page.doc.get()), [&](xmlNode* n) {
    if (name(n) == "tr" && has_attribute(n, "data-ssn")) ++station_rows;
  });
  CHECK(station_rows == planted.deck.network.stations.size());
  xmlNode* map = by_id(page.doc.get(), "network-map");
  REQUIRE(map);
  std::size_t drawn = 0, suspects = 0;
  walk(map->children, [&](xmlNode* n) {
    if (name(n) != "a" || !has_attribute(n, "data-ssn")) return;
    ++drawn;
    if (attribute(n, "class").find("suspect") != std::string::npos) {
      ++suspects;
      CHECK(attribute(n, "data-ssn") == std::to_string(planted.ssn));
    }
  });
  CHECK(drawn == planted.deck.network.stations.size());
  CHECK(suspects == 1);
  CHECK(elements(map, "ellipse").size() >= planted.deck.network.stations.size());
}

TEST_CASE("The HTML page holds the sections the listing printed, and fetches nothing",
          "[html][regression]") {
  const Deck deck = read_deck(arizona_text());
  const RunResults results = compute_results(deck);
  std::map<Section, std::string> skipped{{Section::Correlations, "not asked for"}};
  const std::string html = html_report(deck, results, {0, false, skipped, {}, {}});
  Page page(html);
  REQUIRE(page.doc);
  for (int n = 1; n <= 16; ++n) {
    INFO("section " << n);
    CHECK((by_id(page.doc.get(), "section-" + std::to_string(n)) != nullptr) == (n != 10));
  }
  // No file is fetched: no element names a source or a style sheet outside the page.
  walk(xmlDocGetRootElement(page.doc.get()), [&](xmlNode* n) {
    const std::string src = attribute(n, "src");
    CHECK((src.empty() || src.rfind("data:", 0) == 0));
    CHECK(name(n) != "link");
    const std::string href = attribute(n, "href");
    CHECK((href.empty() || href.front() == '#'));
  });
  // Every table has headings.
  for (xmlNode* table : elements(xmlDocGetRootElement(page.doc.get()), "table"))
    CHECK(!elements(table, "th").empty());
}

TEST_CASE(
    "The map's ellipses are magnified by a nice factor that draws them a few per cent of "
    "the network",
    "[html][regression]") {
  const RunResults results = compute_results(read_deck(arizona_text()));
  // Arizona: 89.4 km from its southernmost to its northernmost station (73.0 km east-west, by
  // M and N cos(phi) of Clarke 1866 at the mean latitude), a largest 95 % ellipse of 3.2734 m
  // (station 2006, the listing's summary): 4 % of 89.4 km is 3,574 m, 1,092 times the ellipse,
  // and the nice factor below that is 1,000.
  CHECK(map_ellipse_factor(results.network) == 1000.0);
}

TEST_CASE("inertc --html writes the same page twice under SOURCE_DATE_EPOCH, and the same listing",
          "[html][regression]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("inertc-html-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string deck = std::string(" '") + INERTC_DATA_DIR + "/tutorial.dat'";
  const std::string env = "SOURCE_DATE_EPOCH=0 ";
  const auto plain = run_process(env + kInertcCommand + deck);
  const auto first =
      run_process(env + kInertcCommand + " --html '" + (dir / "a.html").string() + "'" + deck);
  const auto second =
      run_process(env + kInertcCommand + " --html '" + (dir / "b.html").string() + "'" + deck);
  CHECK(plain.exit_code == 0);
  CHECK(first.exit_code == 0);
  CHECK(first.out == plain.out);
  const std::string a = read_file(dir / "a.html");
  CHECK(a.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(a == read_file(dir / "b.html"));
  fs::remove_all(dir);
}

namespace {

// The headings of a table's columns, in order.
std::vector<std::string> column_headings(xmlNode* table) {
  std::vector<std::string> out;
  for (xmlNode* th : elements(children(table, "thead").at(0), "th")) out.push_back(text(th));
  return out;
}

// "LENGTH (M)" -> "LENGTH": the words, without the unit the page adds in brackets.
std::string without_unit(const std::string& heading) {
  const auto bracket = heading.rfind(" (");
  return bracket != std::string::npos && heading.back() == ')' ? heading.substr(0, bracket)
                                                               : heading;
}

}  // namespace

TEST_CASE("The HTML page heads its columns in the listing's words, units in the heading",
          "[html][regression]") {
  const Deck deck = read_deck(arizona_text());
  const RunResults results = compute_results(deck);
  Page page(html_report(deck, results, {0, false, {}, {}, {}}));
  REQUIRE(page.doc);
  xmlDoc* doc = page.doc.get();

  // Section 6 and section 8 as the listing heads them (its latitude and longitude are in
  // degrees, minutes and seconds, the page's in decimal degrees: the unit says which).
  CHECK(column_headings(by_id(doc, "stations")) ==
        std::vector<std::string>{"SSN", "NAME", "LATITUDE (DEG)", "LONGITUDE (DEG)",
                                 "ELEVATION (M)", "SHIFT NORTH (M)", "SHIFT EAST (M)",
                                 "SHIFT UP (M)", "SD NORTH (M)", "SD EAST (M)", "SD UP (M)", "HELD",
                                 "NEW"});
  CHECK(column_headings(by_id(doc, "residuals")) ==
        std::vector<std::string>{"OBS. NO.", "KIND", "LEG", "FROM SSN", "TO SSN", "COMPONENT",
                                 "V = C - O (M)", "SD OF V (M)", "V/SDV", "REDUNDANCY",
                                 "DECK LINE"});
  CHECK(column_headings(by_id(doc, "parameters-parameters")) ==
        std::vector<std::string>{"CATEGORY", "NUMBER", "UNIT", "VALUE", "SD", "VALUE/SD",
                                 "LEGS USING IT"});

  // Every heading of every table: the listing's capitals, never a JSON member's name, and,
  // but for the members the listing does not print, words the listing itself prints.
  const std::string listing =
      read_file(std::string(INERTC_SOURCE_DIR) + "/tests/regression/golden/arizona.lst");
  const std::set<std::string> not_in_the_listing{
      "KIND",  // of an unknown or a residual: the listing's words for it are in the row
      "OBS. NO.",
      "FROM SSN",
      "TO SSN",  // printed over two lines
      "SEMI-MAJOR AT CONFIDENCE=",
      "SEMI-MINOR AT CONFIDENCE=",
      "UP AT CONFIDENCE=",
      "COVARIANCE NORTH, EAST, UP",
      "SD, A-POSTERIORI",
      "1:A BY SD, A-POSTERIORI",
      "ROUND",
      "LEFT OUT",
      "TESTABLE",
      "REJECTED",
      "W",
      "TAU",
      "W REJECTED",
      "TAU REJECTED",
      "MDB NORTH",
      "MDB EAST",
      "MDB UP",
      "MDB VECTOR NORTH, EAST, UP",
      "BIAS TO NOISE",
      "SSN OF THE SHIFT",
      "UNKNOWN: KIND",
      "UNKNOWN: SSN",
      "UNKNOWN: COMPONENT",
      "UNKNOWN: CATEGORY",
      "UNKNOWN: NUMBER",
      "SD: NORTH",
      "SD: EAST",
      "SD: UP",
      "LINE: FROM",
      "LINE: TO",
      "QUANTITY",
      "ITEM",
      "RESULT",
      "WHY",
      "FACTOR NON-ZEROS"};
  std::size_t headings = 0;
  for (xmlNode* th : elements(xmlDocGetRootElement(doc), "th")) {
    const std::string words = text(th);
    INFO("heading \"" << words << "\" (" << attribute(th, "data-k") << ")");
    CHECK(words.find('_') == std::string::npos);
    CHECK(std::none_of(words.begin(), words.end(), [](char c) { return std::islower(c); }));
    if (attribute(th, "scope") != "col" || words.empty()) continue;
    ++headings;
    const std::string bare = without_unit(words);
    CHECK((not_in_the_listing.count(bare) || listing.find(bare) != std::string::npos));
  }
  CHECK(headings > 150);
}

TEST_CASE("The HTML page's section 2 is the listing's: categories and the legs' parameters",
          "[html][regression]") {
  const Deck deck = read_deck(arizona_text());
  const RunResults results = compute_results(deck);
  Page page(html_report(deck, results, {0, false, {}, {}, {}}));
  REQUIRE(page.doc);
  xmlNode* section = by_id(page.doc.get(), "section-2");
  REQUIRE(section);

  // The listing's section 2, its leg table's rows split into words.
  std::ostringstream printed;
  {
    Listing listing(printed, {deck.title, 0}, 1000000);
    write_allocation(listing, deck);
  }
  std::vector<std::vector<std::string>> listed;
  std::istringstream in(printed.str());
  bool legs = false;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> row{std::istream_iterator<std::string>(words), {}};
    if (row.size() == 4 + kCategories && row.front() == "LEG")
      legs = true;
    else if (legs && row.size() == 4 + kCategories)
      listed.push_back(row);
  }
  REQUIRE(listed.size() == deck.network.legs.size());

  xmlNode* table = by_id(page.doc.get(), "allocation-legs");
  REQUIRE(table);
  CHECK(column_headings(table) == std::vector<std::string>{"LEG", "RUN", "DAY", "DIR", "S1", "S2",
                                                           "S3", "S4", "S5", "S6", "S7", "S8",
                                                           "S9"});
  const auto rows = children(tbody(table), "tr");
  REQUIRE(rows.size() == listed.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::string> cells;
    for (xmlNode* td : children(rows[r], "td")) cells.push_back(text(td));
    INFO("leg row " << r);
    CHECK(cells == listed[r]);
  }

  // The categories: the parameters of each as the JSON counts them (and the listing prints).
  xmlNode* categories = by_id(page.doc.get(), "allocation-categories");
  REQUIRE(categories);
  const nlohmann::ordered_json document = results_json(deck, results, false);
  const auto& counts = document.at("deck").at("allocation").at("parameters_per_category");
  const auto category_rows = children(tbody(categories), "tr");
  REQUIRE(category_rows.size() == kCategories + 1);
  for (int c = 0; c < kCategories; ++c) {
    const auto cells = children(category_rows[c], "td");
    REQUIRE(cells.size() == 4);
    CHECK(text(children(category_rows[c], "th").at(0)) == system_parameter_name(c));
    CHECK(text(cells.back()) == std::to_string(counts.at(c).get<int>()));
  }
  CHECK(text(children(category_rows.back(), "td").at(0)) ==
        std::to_string(document.at("deck").at("allocation").at("parameters").get<int>()));
}

namespace {

// The listing's rule for a length relative accuracy 1:a (docs/LISTING.md, section 9): a
// truncated, not rounded, so that the number and its FGCC class agree; its digits in groups of
// three; and, in the listing's sections (not the study's table), 1:10,000,000 or better written
// ">1:10,000,000", the discrepancy being far below the millimetre of the control.
std::string ratio_rule(double a, bool capped) {
  if (capped && a >= 10'000'000.0) return ">1:10,000,000";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.0f", std::floor(a));
  const std::string digits = buffer;
  std::string out("1:");
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out.push_back(',');
    out.push_back(digits[k]);
  }
  return out;
}

// Section 14's LENGTH: a length's change over its length r, written as the ratio 1:(1/r).
std::string length_change_rule(double r) {
  return r > 0.0 ? ratio_rule(1.0 / r, true) : "-";
}

const std::set<std::string> kDenominators{
    "ratio_propagated",     "ratio_shift",     "ratio_propagated_posterior",
    "min_ratio_propagated", "min_ratio_shift", "min_ratio_propagated_posterior"};
const std::set<std::string> kLengthChanges{"external_length_ratio", "largest_length_sd_ratio"};

struct RatioCell {
  std::string table;
  std::string key;
  double value = 0.0;  // the JSON's, from data-v
  std::string shown;   // the cell's text
};

// Every cell of the page that holds a number under a length-ratio member, in page order: the
// columns of the tables of rows (named by their heading's data-k) and the rows of the tables
// of values (named by the row's data-k).
std::vector<RatioCell> ratio_cells(xmlDoc* doc) {
  std::vector<RatioCell> out;
  const auto is_ratio = [](const std::string& k) {
    return kDenominators.count(k) > 0 || kLengthChanges.count(k) > 0;
  };
  for (xmlNode* table : elements(xmlDocGetRootElement(doc), "table")) {
    const std::string id = attribute(table, "id");
    const auto head = children(table, "thead");
    const auto body = children(table, "tbody");
    if (head.empty() || body.size() != 1) continue;
    std::vector<std::string> keys;
    for (xmlNode* th : elements(head.front(), "th")) keys.push_back(attribute(th, "data-k"));
    for (xmlNode* tr : children(body.front(), "tr")) {
      const auto cells = children(tr, "td");
      const std::string row_key = attribute(tr, "data-k");
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string key = !row_key.empty() ? row_key : c < keys.size() ? keys[c] : "";
        if (!is_ratio(key) || !has_attribute(cells[c], "data-v")) continue;
        out.push_back({id, key, std::stod(attribute(cells[c], "data-v")), text(cells[c])});
      }
    }
  }
  return out;
}

// The listing's lines of section `n` (from its heading to the next section's).
std::vector<std::string> listing_section(const std::string& listing, int n) {
  std::vector<std::string> lines, out;
  std::istringstream in(listing);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const std::regex heading(R"(^ ?(\d{1,2})\. [A-Z].*)");
  int current = -1;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    std::smatch m;
    if (std::regex_match(lines[i], m, heading) && lines[i + 1].find("====") != std::string::npos)
      current = std::stoi(m[1]);
    else if (current == n)
      out.push_back(lines[i]);
  }
  return out;
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), {}};
}

bool is_ratio_word(const std::string& w) {
  static const std::regex ratio(R"(^>?1:[0-9,]+$)");
  return std::regex_match(w, ratio) || w == "UNBOUNDED" || w == "NO SHIFT";
}

// The text of the cell in column `key` of each row of table `id`.
std::vector<std::string> column_texts(xmlDoc* doc, const std::string& id, const std::string& key) {
  xmlNode* table = by_id(doc, id);
  REQUIRE(table);
  std::size_t column = 0;
  const auto heads = elements(children(table, "thead").at(0), "th");
  while (column < heads.size() && attribute(heads[column], "data-k") != key) ++column;
  REQUIRE(column < heads.size());
  std::vector<std::string> out;
  for (xmlNode* tr : children(tbody(table), "tr"))
    out.push_back(text(children(tr, "td").at(column)));
  return out;
}

}  // namespace

TEST_CASE("The HTML page shows every length ratio in the listing's words, the JSON's in data-v",
          "[html][regression]") {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("inertc-html-ratio-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Arizona (section 14 past the cap), its calibration deck (section 9 and the summary past the
  // cap) and the study deck (the study's table, which has no cap).
  std::size_t capped9 = 0, capped14 = 0, study_rows = 0;
  for (const std::string name : {"arizona", "arizona-calibration", "arizona-study"}) {
    INFO(name);
    AdjustmentRequest request;
    request.exports.html_path = (dir / (name + ".html")).string();
    const ProcessResult run =
        run_in_process(read_file(std::string(INERTC_DATA_DIR) + "/" + name + ".dat"), request);
    REQUIRE(run.exit_code == 0);
    const std::string& listing = run.out;
    Page page(read_file(request.exports.html_path));
    REQUIRE(page.doc);
    xmlDoc* doc = page.doc.get();

    // Every ratio cell: the listing's rule applied to the JSON's number.
    const std::vector<RatioCell> cells = ratio_cells(doc);
    CHECK(cells.size() > 10);
    for (const RatioCell& c : cells) {
      INFO(c.table << " " << c.key << " " << c.value);
      if (kLengthChanges.count(c.key))
        CHECK(c.shown == length_change_rule(c.value));
      else
        CHECK(c.shown == ratio_rule(c.value, c.table != "study-study-schemes"));
    }

    // And the listing's own lines. The summary's minima:
    for (const auto& [label, key] :
         {std::pair<std::string, std::string>{"MINIMUM LRA, PROPAGATED, A-PRIORI",
                                              "min_ratio_propagated"},
          {"MINIMUM LRA, PROPAGATED, A-POSTERIORI", "min_ratio_propagated_posterior"},
          {"MINIMUM LRA, FROM SHIFTS", "min_ratio_shift"}}) {
      const auto at = listing.find("   " + label + " ");
      REQUIRE(at != std::string::npos);
      const std::string listed = words_of(listing.substr(at + 3 + label.size(), 40)).at(0);
      xmlNode* table = by_id(doc, "accuracy");
      REQUIRE(table);
      bool found = false;
      for (xmlNode* tr : children(tbody(table), "tr"))
        if (attribute(tr, "data-k") == key) {
          CHECK(text(children(tr, "td").at(0)) == listed);
          found = true;
        }
      CHECK(found);
    }
    // Section 9: the two ratios of each line, in the listing's order.
    std::vector<std::string> listed9;
    for (const std::string& line : listing_section(listing, 9)) {
      std::vector<std::string> ratios;
      for (const std::string& w : words_of(line))
        if (is_ratio_word(w)) ratios.push_back(w);
      if (ratios.size() == 2 && line.rfind("    ", 0) == 0 && std::isdigit(line[4]))
        listed9.insert(listed9.end(), ratios.begin(), ratios.end());
    }
    const auto by_sd = column_texts(doc, "accuracy-length_relative_accuracies", "ratio_propagated");
    const auto by_shift = column_texts(doc, "accuracy-length_relative_accuracies", "ratio_shift");
    REQUIRE(listed9.size() == 2 * by_sd.size());
    for (std::size_t i = 0; i < by_sd.size(); ++i) {
      INFO("section 9 line " << i);
      CHECK(by_sd[i] == listed9[2 * i]);
      CHECK(by_shift[i] == listed9[2 * i + 1]);
      capped9 += (by_shift[i].front() == '>') + (by_sd[i].front() == '>');
    }
    // Section 14: LENGTH of each testable reading, by its deck line and sequence.
    if (by_id(doc, "reliability")) {
      std::map<std::pair<std::string, std::string>, std::string> listed14;
      for (const std::string& line : listing_section(listing, 14)) {
        const auto w = words_of(line);
        if (w.size() == 13 && std::isdigit(w[0][0]) && (is_ratio_word(w[11]) || w[11] == "-"))
          listed14[{w[0], w[1]}] = w[11];
      }
      const auto lines = column_texts(doc, "reliability", "deck_line");
      const auto sequences = column_texts(doc, "reliability", "sequence");
      const auto lengths = column_texts(doc, "reliability", "external_length_ratio");
      std::size_t compared = 0;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto it = listed14.find({lines[i], sequences[i]});
        if (it == listed14.end()) continue;  // not testable: no LENGTH
        INFO("section 14 line " << lines[i]);
        CHECK(lengths[i] == it->second);
        ++compared;
        capped14 += lengths[i].front() == '>';
      }
      CHECK(compared == listed14.size());
      CHECK(compared > 100);
    }
    // Section 11: each scheme's minimum ratio by shifts, as the study's table prints it.
    if (by_id(doc, "study-study-schemes")) {
      std::map<std::string, std::string> listed11;
      for (const std::string& line : listing_section(listing, 11)) {
        const auto w = words_of(line);
        for (std::size_t i = 2; i < w.size(); ++i)
          if (w.size() > 8 && std::isdigit(w[0][0]) && is_ratio_word(w[i]) && !listed11.count(w[1]))
            listed11[w[1]] = w[i];
      }
      const auto schemes = column_texts(doc, "study-study-schemes", "scheme");
      const auto ratios = column_texts(doc, "study-study-schemes", "min_ratio_shift");
      for (std::size_t i = 0; i < schemes.size(); ++i) {
        if (!listed11.count(schemes[i])) continue;
        INFO("scheme " << schemes[i]);
        CHECK(ratios[i] == listed11.at(schemes[i]));
        ++study_rows;
      }
    }
  }
  CHECK(capped9 > 0);
  CHECK(capped14 > 0);
  CHECK(study_rows > 20);
  fs::remove_all(dir);
}

TEST_CASE("The HTML page's sections 3 and 5 are laid out as the listing's", "[html][regression]") {
  const std::string deck_text = arizona_text();
  const ProcessResult run = run_in_process(deck_text);
  REQUIRE(run.exit_code == 0);
  const Deck deck = read_deck(deck_text);
  const RunResults results = compute_results(deck);
  Page page(html_report(deck, results, {0, false, {}, {}, {}}));
  REQUIRE(page.doc);
  xmlDoc* doc = page.doc.get();

  // Section 3: the candidates of ORDER=AUTO (name, factor non-zeros, operations, TAKEN), and
  // PROFILE and HALF-BANDWIDTH by BEFORE, AFTER, REDUCTION, BANKER, as the listing's rows.
  const std::vector<std::string> listed3 = listing_section(run.out, 3);
  const auto listed_row = [&](const std::string& first) {
    for (const std::string& line : listed3) {
      const auto w = words_of(line);
      if (!w.empty() && w.front() == first) return w;
    }
    FAIL("no row " << first << " in the listing's section 3");
    return std::vector<std::string>{};
  };
  xmlNode* candidates = by_id(doc, "ordering-candidates");
  REQUIRE(candidates);
  CHECK(column_headings(candidates) == std::vector<std::string>{"CANDIDATES OF ORDER=AUTO",
                                                                "FACTOR NON-ZEROS",
                                                                "OPERATIONS (FLOPS)", "TAKEN"});
  const auto candidate_rows = children(tbody(candidates), "tr");
  CHECK(candidate_rows.size() == 3);
  std::size_t taken = 0;
  for (xmlNode* tr : candidate_rows) {
    std::vector<std::string> cells;
    for (xmlNode* td : children(tr, "td")) cells.push_back(text(td));
    REQUIRE(cells.size() == 4);
    INFO("candidate " << cells[0]);
    const auto w = listed_row(cells[0]);
    REQUIRE(w.size() >= 3);
    CHECK(cells[1] == w[1]);
    // The listing prints the operations as 3.3247E+05, the JSON (and the page) in full.
    CHECK(std::abs(std::stod(cells[2]) - std::stod(w[2])) <= 5e-5 * std::stod(w[2]));
    CHECK((cells[3] == "TAKEN") == (w.size() == 4 && w[3] == "TAKEN"));
    taken += cells[3] == "TAKEN";
  }
  CHECK(taken == 1);
  xmlNode* measures = by_id(doc, "ordering-measures");
  REQUIRE(measures);
  std::vector<std::string> heads = column_headings(measures);
  CHECK(heads == std::vector<std::string>{"", "BEFORE", "AFTER", "REDUCTION", "BANKER"});
  const auto measure_rows = children(tbody(measures), "tr");
  REQUIRE(measure_rows.size() == 2);
  for (xmlNode* tr : measure_rows) {
    std::vector<std::string> shown{text(children(tr, "th").at(0))};
    for (xmlNode* td : children(tr, "td"))
      for (const std::string& w : words_of(text(td))) shown.push_back(w);
    CHECK(shown == listed_row(shown.front()));
  }

  // Section 5: each labelled value of the listing (label, then its number), in its order, is a
  // row of the page's tables with the same words and number. Not on the page: the standard
  // deviation of unit weight, the root the listing takes of the variance, which the JSON does
  // not hold; the page's ALPHA and DF rows are the listing's chi-square heading.
  // (A label's words are one blank apart; two or more end it.)
  const std::regex labelled(
      R"(^   ([A-Z](?:[-A-Z0-9,.()*=/]| (?! ))*[A-Z)])  +(-?[0-9]+(\.[0-9]+)?)(  .*)?$)");
  std::vector<std::pair<std::string, double>> listed5;
  for (const std::string& line : listing_section(run.out, 5)) {
    std::smatch m;
    if (std::regex_match(line, m, labelled) && m[1] != "STANDARD DEVIATION OF UNIT WEIGHT")
      listed5.emplace_back(m[1], std::stod(m[2]));
  }
  std::vector<std::pair<std::string, double>> shown5;
  for (const char* id : {"statistics-observations", "statistics-unknowns", "statistics-variance",
                         "statistics-chi_square"}) {
    xmlNode* table = by_id(doc, id);
    REQUIRE(table);
    for (xmlNode* tr : children(tbody(table), "tr")) {
      const std::string key = attribute(tr, "data-k");
      if (key == "alpha" || key == "df" || key == "accepted" || key == "one_sided_accepted")
        continue;
      xmlNode* td = children(tr, "td").at(0);
      const std::string v = has_attribute(td, "data-v") ? attribute(td, "data-v") : text(td);
      shown5.emplace_back(text(children(tr, "th").at(0)), std::stod(v));
    }
  }
  REQUIRE(shown5.size() == listed5.size());
  for (std::size_t i = 0; i < shown5.size(); ++i) {
    INFO(listed5[i].first);
    CHECK(shown5[i].first == listed5[i].first);
    CHECK(std::abs(shown5[i].second - listed5[i].second) <= 5e-7);
  }
  CHECK(listed5.size() == 15);
  // The poorly determined unknowns: the listing's three columns first.
  const auto poorly = column_headings(by_id(doc, "statistics-poorly_determined"));
  REQUIRE(poorly.size() >= 3);
  CHECK(std::vector<std::string>(poorly.begin(), poorly.begin() + 3) ==
        std::vector<std::string>{"UNKNOWN", "DETERMINACY", "PIVOT RATIO IN THIS ORDER"});
}
