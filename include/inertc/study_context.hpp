#pragma once
/// \file study_context.hpp
/// What the schemes of one allocation study share (issue 6; thesis §4.1, §4.3.1). Every scheme
/// adjusts the same readings of the same stations; only the parameter columns of the normal
/// matrix change. Computed once per deck, before the schemes run in parallel, and read-only
/// afterwards, so that the workers share it without locks.
///
/// What is reused, and what is not (measured with callgrind on the ALL216 study of
/// data/arizona-study.dat; see tests/bench/bench_study.cpp):
///  - the profile ordering of the stations (BANKER, RCM): 37 % of a scheme's instructions went
///    to ordering the whole graph again. The stations are ordered once, by station (the three
///    coordinates of a station together, on the graph of consecutive readings), and each
///    scheme's parameters are numbered right after the last station they touch. The solution
///    does not depend on the ordering (it changes V'PV by rounding only).
///  - the directly connected lines (§3.3.3) and their preliminary geodesic lengths.
/// AMD, METIS and NATURAL stay per scheme: CHOLMOD's orderings cost little at this size.

#include <vector>

#include "inertc/deck.hpp"
#include "inertc/length_relative_accuracy.hpp"
#include "inertc/ordering.hpp"

namespace inertc {

struct StudyContext {
  /// The ordering every scheme's adjustment uses (named after the deck's ORDER=).
  Ordering ordering;
  /// directly_connected_lines(deck.network).
  std::vector<Line> lines;
};

/// The context of a deck's study: the deck's ORDER= with the station part computed once.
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
