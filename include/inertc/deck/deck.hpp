#pragma once
/// \file deck.hpp
/// Everything a deck says (data/DECK-FORMAT.md): the data model the reader builds in its
/// second pass, the writer writes, and the adjustment reads.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/ellipsoid.hpp"
#include "inertc/deck/network.hpp"
#include "inertc/deck/options.hpp"

namespace inertc {

/// A `*PW*` record: an a-priori value and standard error for one parameter, or for every
/// parameter of a category, observed directly (thesis §4.3.3).
struct ParameterWeight {
  int category = 0;            ///< 0..8 for S1..S9 (card column 11 holds 1..9)
  std::optional<int> number;   ///< parameter number k within the category; none: all of them
  double value = 0.0;          ///< in the units of eq. 3.2
  double sd = 0.0;             ///< its standard error, same units, > 0
  std::size_t before_leg = 0;  ///< where it stood: index of the next leg (for the writer)
  int line = 0;
};

/// Where the allocation came from.
enum class AllocationSource {
  Default,   ///< neither `*AS*` nor `*AL*`: scheme AAA
  Scheme,    ///< an `*AS*` record
  Controls,  ///< `*AL*` records
};

/// Records read, by code, for the deck summary.
using RecordCounts = std::map<std::string, int>;

struct Deck {
  std::string title;  ///< `*AA*` columns 11-80, trailing blanks removed
  Ellipsoid ellipsoid = Ellipsoid::grs80();
  bool ellipsoid_from_deck = false;  ///< a `*13*` record was present

  Options options;
  /// The `KEY=VALUE` tokens of each `*OP*` card, as written (the writer reproduces them).
  std::vector<std::vector<std::string>> option_cards;

  Network network;

  AllocationSource allocation_source = AllocationSource::Default;
  SchemeCode scheme;                        ///< with Scheme (and Default: AAA)
  std::string scheme_text;                  ///< the `*AS*` code as written ("DCA")
  std::vector<AllocationControl> controls;  ///< with Controls, in deck order
  Allocation allocation;                    ///< leg x category -> parameter

  std::vector<ParameterWeight> weights;

  /// The tokens of each `*ST*` card, as written ("ALL96", "DCA", ...).
  std::vector<std::vector<std::string>> study_cards;
  /// The study's schemes, expanded (ALL96, ALL216) and in order, duplicates removed.
  std::vector<SchemeCode> study;
  /// `*ST*SEARCH` or `*ST*EXHAUSTIVE`: the allocation search asked for, if any.
  std::optional<SearchMode> search;

  RecordCounts record_counts;

  /// The allocation as the JSON, the plots and the maps label it: the scheme's code ("DCA",
  /// "DCADCACCA"; "AAA" by default), or "*AL*" when control records spell it out.
  [[nodiscard]] std::string scheme_code() const {
    return allocation_source == AllocationSource::Controls ? std::string("*AL*")
                                                           : scheme.to_string();
  }
};

}  // namespace inertc
