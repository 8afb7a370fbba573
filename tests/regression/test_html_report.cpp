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
      REQUIRE(cells.size() == 1);
      check_cell(cells.front(), member(source, key), id + " " + key, tally);
    }
  }
}

// The JSON behind a table's id: "<prefix>-<member>-<member>...", the prefix naming its part.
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
  for (std::size_t i = 1; i < parts.size(); ++i) v = &v->at(parts[i]);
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

TEST_CASE("Every number of the HTML page's sections 5, 6 and 13 is the JSON's",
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
      sections{{5,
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
    CHECK(tally.numbers > 20);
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
