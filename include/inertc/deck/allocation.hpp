#pragma once
/// \file allocation.hpp
/// Allocation of the nine system parameters S1..S9 to legs (thesis §4.1, §4.3.1): which
/// parameter of each category every leg uses, built from an `*AS*` scheme code (letters A-F)
/// or from `*AL*` allocation-control records.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/network.hpp"
#include "inertc/deck/observation_model.hpp"

namespace inertc {

/// How one category is allocated (thesis §4.3.1).
enum class AllocationLetter {
  A,    ///< one set per leg
  B,    ///< one set per run
  C,    ///< one set per direction per day
  D,    ///< one set per day
  E,    ///< one set per direction for all days
  F,    ///< one set for all days
  Off,  ///< '-': the category is left out of the model
};

/// The allocation searches an `*ST*` record can ask for (allocation_search.hpp): a stepwise
/// SEARCH from the finest scheme, or an EXHAUSTIVE screening of all 6^9 schemes.
enum class SearchMode { Search, Exhaustive };

/// An allocation scheme: one letter per category S1..S9.
struct SchemeCode {
  std::array<AllocationLetter, kCategories> letters{};

  /// Parses a three-letter group code ("DCA") or a nine-letter code ("DCADCACCA", '-' for off).
  /// Leading and trailing blanks are ignored (a card field); letters are upper case; a
  /// three-letter code allocates every group ('-' only in nine-letter codes).
  /// Returns nothing if the text is not a valid code.
  [[nodiscard]] static std::optional<SchemeCode> parse(std::string_view text);
  /// A three-letter code where every group is allocated alike, else nine letters.
  [[nodiscard]] std::string to_string() const;
  /// True when all categories of each group share a letter (and none is off).
  [[nodiscard]] bool is_group_code() const;
  friend bool operator==(const SchemeCode&, const SchemeCode&) = default;
};

/// The 96 schemes of the thesis' Appendix 1 (at most two different letters in the group
/// code), in the order of the appendix (adjustment numbers 1-96).
[[nodiscard]] std::vector<SchemeCode> appendix1_schemes();
/// Every group code, AAA ... FFF (216).
[[nodiscard]] std::vector<SchemeCode> all_group_schemes();

/// One field of an `*AL*` record.
struct ControlField {
  enum class Kind { NoChange, New, Reuse, Off };
  Kind kind = Kind::NoChange;
  int reuse = 0;  ///< with Reuse: the parameter number k (1-based) within the category
};

/// An `*AL*` record, acting on the legs that follow it.
struct AllocationControl {
  std::array<ControlField, kCategories> fields{};
  std::size_t before_leg = 0;  ///< index of the first leg it acts on (legs.size() if none)
  int line = 0;
};

/// The allocation: for every leg and category, the parameter it uses (numbered from 1 within
/// its category), or none when the category is off for that leg.
class Allocation {
 public:
  Allocation() = default;
  Allocation(std::vector<std::array<std::optional<int>, kCategories>> leg_parameters,
             std::array<int, kCategories> counts);

  /// Parameter number (1-based, within the category) used by leg `leg_index` for category
  /// `category` (0..8 for S1..S9), or nothing.
  [[nodiscard]] std::optional<int> parameter(std::size_t leg_index, int category) const {
    return legs_[leg_index][category];
  }
  /// Number of parameters of a category.
  [[nodiscard]] int count(int category) const { return counts_[category]; }
  /// Number of parameters of all categories.
  [[nodiscard]] int total() const;
  /// Indices of the legs that use parameter `number` of `category`, in deck order.
  [[nodiscard]] std::vector<std::size_t> legs_using(int category, int number) const;
  [[nodiscard]] std::size_t leg_count() const { return legs_.size(); }

 private:
  std::vector<std::array<std::optional<int>, kCategories>> legs_;
  std::array<int, kCategories> counts_{};
};

/// The allocation a scheme derives from the legs' runs, days and directions (§4.3.1).
/// Parameters are numbered in the order of the legs. The day of a leg is its run's day.
[[nodiscard]] Allocation allocate(const SchemeCode& scheme, const Network& network);

/// The allocation `*AL*` records spell out (already validated by the reader).
[[nodiscard]] Allocation allocate(const std::vector<AllocationControl>& controls,
                                  std::size_t leg_count);

/// True when `coarse` is `fine` with some parameters constrained (thesis §3.3.1), so that the
/// F-test between the two adjustments is valid: in every category, every parameter set of
/// `coarse` is a union of parameter sets of `fine`, and a leg without a `fine` parameter has no
/// `coarse` parameter. A `fine` set whose legs have no `coarse` parameter is allowed (the
/// parameter is constrained to zero). Equal allocations are constraints of each other; on the
/// thesis' network (Table 2) this reproduces the twelve arrows of Figure 2 between letters.
/// Throws std::invalid_argument when the two allocations cover different numbers of legs.
[[nodiscard]] bool is_constraint_of(const Allocation& coarse, const Allocation& fine);

}  // namespace inertc
