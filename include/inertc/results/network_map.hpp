#pragma once
/// \file network_map.hpp
/// The adjusted network as the map exports (--geojson, --kml, --csv) and the network figure of
/// --plots show it: stations with their adjusted positions, shifts, standard deviations and
/// confidence error ellipses (at the deck's CONFIDENCE=, ELLIPSES=; 95 %, a-priori, by default);
/// legs as the stations their readings visit; the lines of the accuracy analysis (listing section
/// 9) with their ratios. Built once per run from the results, so that every export prints the same
/// numbers; each export is a pure function of this value.
///
/// Units: radians (longitude positive east) and metres, as everywhere at interfaces.

#include <optional>
#include <string>
#include <vector>

#include "inertc/adjustment/accuracy.hpp"
#include "inertc/adjustment/adjustment.hpp"
#include "inertc/adjustment/adjustment_report.hpp"
#include "inertc/adjustment/position_quality.hpp"
#include "inertc/deck/deck.hpp"
#include "inertc/deck/deck_checks.hpp"
#include "inertc/quality/data_snooping.hpp"
#include "inertc/results/map_datum.hpp"

namespace inertc {

/// How a station enters the adjustment.
enum class StationRole {
  Held,   ///< `*80*` and `*FX*`: its coordinates are observed
  Known,  ///< `*80*` only: preliminary coordinates, adjusted freely
  New,    ///< no `*80*`: positioned from its readings
};

/// "held", "known" or "new".
[[nodiscard]] const char* role_name(StationRole role);

/// A reading of the station that the iterated data snooping found suspect (section 13).
struct MapSuspect {
  int deck_line = 0;
  std::string sequence;  ///< columns 1-6 of the card
  int leg = 0;           ///< `*LG*` number
  int round = 0;         ///< 1 for the most suspect reading of the deck
  double statistic = 0.0;
  double critical = 0.0;
  double north = 0.0;  ///< the estimated blunder, metres
  double east = 0.0;
  double up = 0.0;
};

struct MapStation {
  AdjustedStation adjusted;
  PositionQuality quality;  ///< its covariance and error ellipses (section 6's)
  StationRole role = StationRole::Known;
  std::string state_code;  ///< `*80*` columns 77-78
  /// The deck checks' warnings about the station (section 1), their messages.
  std::vector<std::string> warnings;
  /// Its suspect readings, most suspect first.
  std::vector<MapSuspect> suspects;
};

struct MapLeg {
  int number = 0;
  int run = 0;
  CivilDate date;
  Direction direction = Direction::North;
  bool forward = true;  ///< the first leg of its run
  /// Indices into NetworkMap::stations of the stations its readings visit, in order, a
  /// repeat reading of the same station (after a zero-velocity update) once.
  std::vector<std::size_t> stations;
  std::size_t readings = 0;
};

struct MapLine {
  std::size_t from = 0;  ///< into NetworkMap::stations
  std::size_t to = 0;
  std::optional<LineAccuracy> accuracy;  ///< none for a line that could not be evaluated
  std::string reason;                    ///< why not
  bool weakest_propagated = false;       ///< the minimum ratio by error propagation
  bool weakest_shift = false;            ///< the minimum ratio by length shifts
};

/// How a map's positions were carried from the deck's datum to WGS 84 (map_datum.hpp).
struct MapTransformation {
  int source_epsg = 0;                  ///< the deck's datum: 4267, 4269, 4326
  std::string source_datum;             ///< its `*13*` name
  std::vector<std::string> operations;  ///< PROJ's, by name
  std::optional<double> accuracy_m;     ///< EPSG's stated accuracy; none when not stated
};

struct NetworkMap {
  std::string title;   ///< the deck's `*AA*`
  std::string scheme;  ///< the allocation adjusted ("DCA", or "*AL*")
  Ellipsoid ellipsoid = Ellipsoid::grs80();
  bool converged = false;
  /// The level and the variance of unit weight of every station's `quality.confidence`: what
  /// the maps print beside the ellipses they draw.
  ConfidenceLevel ellipses;
  std::vector<MapStation> stations;  ///< Network::stations order
  std::vector<MapLeg> legs;          ///< deck order
  std::vector<MapLine> lines;        ///< evaluated ones first (section 9's order), then the rest
  std::optional<AccuracySummary> summary;
  /// The FGCC order and class reached: by the smaller of the two minimum ratios (as the
  /// listing's section 9 and the JSON's fgcc_class).
  std::optional<FgccClass> fgcc;
  /// Set by on_wgs84(): the positions are WGS 84, carried there so. None: the deck's datum.
  std::optional<MapTransformation> wgs84;
};

/// `quality` is station_qualities(deck, result), computed once for the listing and the map.
[[nodiscard]] NetworkMap network_map(const Deck& deck, const AdjustmentResult& result,
                                     const AccuracyAnalysis& accuracy,
                                     const std::vector<StationQuality>& quality);

/// The map with every station's adjusted position carried from the deck's datum (EPSG:
/// `source_epsg`, map_datum_epsg()) to WGS 84 by PROJ, and the ellipsoid WGS 84's: what
/// --geojson and --kml write. Shifts, standard deviations and ellipses are unchanged (a datum
/// shift of tens of metres changes them by far less than their last digit).
[[nodiscard]] NetworkMap on_wgs84(NetworkMap map, int source_epsg);

/// PROJ's operations of a transformation, "; "-separated.
[[nodiscard]] std::string operations_text(const MapTransformation& t);
/// Where the map's positions are, in a sentence for the maps: the deck's datum, or carried to
/// WGS 84 by which operation of which PROJ, with what stated accuracy.
[[nodiscard]] std::string datum_note(const NetworkMap& map);

/// The map with the deck checks' warnings and the data snooping's suspects (when it ran) put
/// on the stations they name: what the maps show of the quality control.
void add_quality_control(NetworkMap& map, const DeckChecks& checks,
                         const std::vector<Suspect>& suspects);

}  // namespace inertc
