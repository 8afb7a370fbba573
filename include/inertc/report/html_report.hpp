#pragma once
/// \file html_report.hpp
/// `inertc --html FILE`: the results of a run as one self-contained HTML page for a browser, the
/// third printer beside the listing (listing_adjustment.hpp) and the JSON (json_writer.hpp).
///
/// The page computes nothing: its tables are the members the JSON writer makes from the results
/// (results_json()), so every number in it is the JSON's, written in full in the cell's
/// `data-v` attribute and shown rounded; its summary is the listing's summary (section 0), each
/// line linked to its section and to the deck line it names; which sections it holds, and why
/// the others are left out, is what the listing printed (Listing::skipped()); and its map is
/// drawn from the run's NetworkMap, as the network figure of `--plots` is.
///
/// What the page holds (docs/LISTING.md, "The HTML page"):
///  - `<section id="summary">`, then one `<section id="section-N">` per printed section N of
///    the listing, each with `<table>`s whose columns are the JSON members (`<th data-k>`),
///    headed in the listing's words with the unit in the heading; section 2 also has the
///    listing's table of the parameter number each category uses, leg by leg (from the deck's
///    allocation, as write_allocation() prints it);
///  - station rows `<tr data-ssn>` (section 6, id `station-SSN`), reading rows `<tr id="line-N">`
///    (N the deck line: section 14's rows, or section 8's first row of the line without it);
///  - the network map as inline SVG (stations, held stations, legs by direction, the ellipses at
///  CONFIDENCE=,
///    magnified by the factor its legend states, suspects and warned stations, a scale bar and
///    a north arrow, a `<title>` per station);
///  - the figures of `--plots`, inline as data: URIs, when they were drawn;
///  - CSS for screen and print (tables not cut through a row), and a little JavaScript that
///    sorts a table by a clicked heading and opens the collapsed tables before printing. No file
///    is fetched when the page is opened, and it reads the same with scripts off.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct NetworkMap;  // network_map.hpp
struct RunResults;  // run_results.hpp

/// A figure of `--plots` for the page: its caption and its SVG file's text.
struct HtmlFigure {
  std::string caption;
  std::string svg;
};

/// What the page shows besides the results.
struct HtmlContext {
  std::int64_t utc_seconds = 0;  ///< the run's date and time (run_time.hpp)
  bool print_times = true;       ///< false under SOURCE_DATE_EPOCH, as for the JSON
  /// The sections the listing left out, and why (Listing::skipped()).
  std::map<Section, std::string> skipped;
  /// The lines the listing's end printed about what else the run made (the plots).
  std::vector<std::string> notes;
  std::vector<HtmlFigure> figures;
};

/// The whole page: a pure function of the deck, the results and `context`.
[[nodiscard]] std::string html_report(const Deck& deck, const RunResults& results,
                                      const HtmlContext& context);

/// The magnification of the map's confidence ellipses: the largest drawn as about 4 % of the
/// network's extent (nice_magnification(), network_figure.hpp).
[[nodiscard]] double map_ellipse_factor(const NetworkMap& map);

}  // namespace inertc
