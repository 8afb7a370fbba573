#pragma once
/// \file deck_checks.hpp
/// Checks of a deck that need no adjustment: how each leg closes on its closing update, how
/// the forward and reverse legs of each run agree at the marks they share, and warnings about
/// cards that look wrong (a new point seen by one leg only or lying a few metres from another
/// station, a reading far from its station's `*80*` position once the leg's drift is removed, an
/// `*80*` station no leg observes). Warnings are never fatal; each names the deck line and the
/// card's sequence number (columns 1-6). A station no leg observes is left out of the adjustment
/// (without_unobserved_stations), since nothing but its own `*80*` (and `*FX*`) card would
/// determine it.
///
/// Units: metres; positions compared as north/east/up offsets with the radii of curvature M
/// and N cos(phi) of the deck's ellipsoid at the mean latitude, distances along the geodesic.

#include <optional>
#include <string>
#include <vector>

#include "inertc/deck/deck.hpp"

namespace inertc {

/// Thresholds of the warnings.
struct DeckCheckOptions {
  /// A reading farther than this (horizontally, metres) from its station's `*80*` position,
  /// once the leg's drift there is removed, is warned about: deck option FARREADING. The drift
  /// is the trend in the terms of eq. 3.2 (1, t, t^2 and the distance travelled north and east)
  /// of the offsets (reading - `*80*`) of the leg's other readings of known stations, fitted
  /// robustly (deck_checks.cpp says how).
  double far_reading = 50.0;
  /// A new point that lies within this horizontal distance (metres) of another station is
  /// warned about: a mistyped station number. A new point's position is its first reading less
  /// the drift its leg shows there (the offsets from `*80*` of the leg's neighbouring readings
  /// of known stations, interpolated in time).
  double near_station = 5.0;
};

/// What a warning is about; to_string gives the JSON `kind`.
enum class WarningKind {
  NewStationOneLeg,       ///< "new_station_one_leg"
  NewStationNearStation,  ///< "new_station_near_station"
  FarReading,             ///< "far_reading"
  UnobservedStation,      ///< "unobserved_station"
};
[[nodiscard]] std::string to_string(WarningKind kind);

/// One warning about one card.
struct DeckWarning {
  WarningKind kind = WarningKind::FarReading;
  int deck_line = 0;
  std::string sequence;  ///< columns 1-6 of the card, blanks removed (empty when blank)
  int ssn = 0;
  std::string message;  ///< one sentence naming the card ("deck line 460, sequence 460: ...")
};

/// "deck line 460, sequence 460" (or "deck line 460, no sequence number").
[[nodiscard]] std::string card_reference(int line, const std::string& sequence);

/// How one leg closes: its closing `*UP*` reading minus the closing station's `*80*`
/// position, less the same offset at its starting update (zero when the system was set to
/// the `*80*` coordinates there, as it usually is).
struct LegClosure {
  int leg = 0;           ///< `*LG*` number
  int ssn = 0;           ///< closing station
  int deck_line = 0;     ///< of the closing `*UP*`
  std::string sequence;  ///< of the closing `*UP*`
  double north = 0.0;    ///< metres
  double east = 0.0;
  double up = 0.0;
  double length = 0.0;  ///< horizontal length of the leg along its readings, metres
  /// Horizontal closure sqrt(north^2 + east^2) in parts per million of `length`; none for a
  /// leg of zero length.
  std::optional<double> ppm;
};

/// Forward against reverse at one mark both legs of a run observe.
struct RunComparison {
  int run = 0;
  int forward_leg = 0;  ///< the run's first leg in the deck
  int reverse_leg = 0;  ///< a later leg of the run
  int ssn = 0;
  int forward_line = 0;  ///< deck line of the forward leg's (first) reading of the mark
  int reverse_line = 0;  ///< the same in the reverse leg
  double north = 0.0;    ///< forward minus reverse reading, metres
  double east = 0.0;
  double up = 0.0;
  [[nodiscard]] double horizontal() const;
};

struct DeckChecks {
  std::vector<LegClosure> closures;            ///< legs with a closing update, in deck order
  std::vector<int> legs_without_closure;       ///< legs that end on a mark
  std::vector<RunComparison> run_comparisons;  ///< runs in order, marks in forward order
  std::vector<DeckWarning> warnings;           ///< in deck-line order
  std::vector<int> unobserved;                 ///< SSNs of `*80*` stations no leg reads
};

/// All the checks of a deck. Readings of stations the network lacks are skipped (the reader
/// does not let them through).
[[nodiscard]] DeckChecks check_deck(const Deck& deck, const DeckCheckOptions& options = {});

/// The options the deck asks for (FARREADING).
[[nodiscard]] DeckCheckOptions deck_check_options(const Deck& deck);

/// What most likely made an adjustment of the deck fail to converge, in words for the message
/// and the summary: the readings the far-reading check warned of (a wrong station number moves
/// a reading kilometres, and eq. 3.2 is then far from linear), by deck line; or that there are
/// none farther than `far_reading` metres (FARREADING).
[[nodiscard]] std::string likely_divergence_cause(const DeckChecks& checks, double far_reading);

/// SSNs of the `*80*` stations that no leg reads, in deck order.
[[nodiscard]] std::vector<int> unobserved_stations(const Network& network);

/// The deck without those stations and their `*FX*` records: what is adjusted.
[[nodiscard]] Deck without_unobserved_stations(const Deck& deck);

}  // namespace inertc
