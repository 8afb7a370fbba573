#pragma once
/// \file study_context.hpp
/// What the schemes of one allocation study share (issue 6; thesis §4.1, §4.3.1). Every scheme
/// adjusts the same readings of the same stations; only the parameter columns of the normal
/// matrix change. Computed once per deck, before the schemes run in parallel, and read-only
/// afterwards, so that the workers share it without locks.
///
/// What is reused, and what is not (callgrind instruction counts, Ir, of the ALL216 study of
/// data/arizona-study.dat; tests/bench/bench_study.cpp has the times):
///  - reused: the directly connected lines (§3.3.3); the nesting of the schemes, category by
///    category (study.cpp); each scheme skips the profile figures of listing section 3.
///  - not reused, the ordering of the stations. Banker over each scheme's whole graph is 37 %
///    of a scheme's Ir (18.6e6 of 49.8e6), but the stations ordered once (the graph of
///    consecutive readings, a station's coordinates together, station_ordering) with each
///    parameter right after the last station it touches (with_parameters) gives the factor of
///    AAA 68634 non-zeros instead of Banker's 13410, of DCA 29061 instead of 8677: the whole
///    study rose from 11.7e9 to 18.2e9 Ir. A per-leg parameter touches stations spread over
///    the network, and only an ordering of the whole graph interleaves them well. Both
///    functions stay, tested, for decks with few parameters (FFF: 1413 against 2847).
///  - not reused yet: the pattern of N (6.6e6 Ir, 13 % of a scheme) — the station columns come
///    first in N, so their entries and the rows' slots into them are the same in every scheme
///    (with the cross-coordinate terms kept as explicit zeros where a category is off) and only
///    the parameter columns would be built per scheme; the observations (0.5e6 Ir, 1 %).
///
#include <vector>

#include "inertc/deck.hpp"
#include "inertc/length_relative_accuracy.hpp"
#include "inertc/ordering.hpp"

namespace inertc {

struct StudyContext {
  /// The ordering every scheme's adjustment uses: CHOLMOD's AMD, whatever the deck's ORDER=.
  /// A scheme's results do not depend on the ordering (the tests hold every ORDER to 1e-9),
  /// the study lists no ordering figures, and AMD computes an ordering of about the same fill
  /// in a fraction of Banker's time (Arizona AAA 8.7 ms against 17.4 ms per adjustment, DCA
  /// 5.4 against 8.6). ORDER= governs the deck's main adjustment, whose section 3 shows it.
  Ordering ordering;
  /// directly_connected_lines(deck.network).
  std::vector<Line> lines;
};

/// The context of a deck's study.
[[nodiscard]] StudyContext study_context(const Deck& deck);

/// The stations' coordinates (unknowns 0 .. 3 stations - 1) ordered by `method` (BANKER or RCM)
/// on the graph where a station's three coordinates are adjacent to each other and to those of
/// every station read next to it in a leg: the station-station part of every scheme's normal
/// matrix, whatever the allocation (cross-coordinate terms included).
[[nodiscard]] Permutation station_ordering(const Network& network, OrderingMethod method);

/// The ordering of a whole normal matrix from an ordering of its station unknowns: the station
/// unknowns in `stations` order, each parameter (unknowns from stations.size() on) right after
/// the last station unknown of its column of `pattern` (parameters of the same place in index
/// order; a parameter without stations at the end). For a fixed order of the stations this
/// keeps each parameter's row of the factor as short as its stations allow.
[[nodiscard]] Permutation with_parameters(const Permutation& stations,
                                          const SparsityPattern& pattern);

}  // namespace inertc
