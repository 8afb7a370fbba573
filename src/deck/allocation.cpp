#include "inertc/deck/allocation.hpp"

#include <cassert>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace inertc {

namespace {

constexpr std::string_view kLetters = "ABCDEF";
constexpr std::array<AllocationLetter, 6> kGroupLetters{AllocationLetter::A, AllocationLetter::B,
                                                        AllocationLetter::C, AllocationLetter::D,
                                                        AllocationLetter::E, AllocationLetter::F};

std::optional<AllocationLetter> letter_from_char(char c, bool allow_off) {
  if (allow_off && c == '-') return AllocationLetter::Off;
  const auto pos = kLetters.find(c);
  if (pos == std::string_view::npos) return std::nullopt;
  return kGroupLetters[pos];
}

char char_from_letter(AllocationLetter letter) {
  if (letter == AllocationLetter::Off) return '-';
  return kLetters[static_cast<std::size_t>(letter)];
}

std::string_view trim_blanks(std::string_view text) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(' ');
  return text.substr(first, last - first + 1);
}

SchemeCode from_group_letters(AllocationLetter g1, AllocationLetter g2, AllocationLetter g3) {
  const std::array<AllocationLetter, 3> groups{g1, g2, g3};
  SchemeCode code;
  for (int c = 0; c < kCategories; ++c) code.letters[c] = groups[kGroupOfCategory[c]];
  return code;
}

/// The key that identifies a leg's parameter set under one letter (§4.3.1): legs with equal
/// keys share a parameter. The day is the run's day so that every run lies within one day.
using SetKey = std::pair<long, int>;

SetKey set_key(AllocationLetter letter, std::size_t leg_index, const Network& network) {
  const Leg& leg = network.legs[leg_index];
  const long day = network.run_of(leg).day.days_since_epoch();
  const int direction = static_cast<int>(leg.direction);
  switch (letter) {
    case AllocationLetter::A:
      return {static_cast<long>(leg_index), 0};
    case AllocationLetter::B:
      return {static_cast<long>(leg.run), 0};
    case AllocationLetter::C:
      return {day, direction};
    case AllocationLetter::D:
      return {day, 0};
    case AllocationLetter::E:
      return {0, direction};
    case AllocationLetter::F:
    case AllocationLetter::Off:
      break;
  }
  return {0, 0};
}

using LegParameters = std::vector<std::array<std::optional<int>, kCategories>>;

/// Numbers one category's sets 1.. in order of first appearance in deck order.
int number_category(AllocationLetter letter, int category, const Network& network,
                    LegParameters& legs) {
  if (letter == AllocationLetter::Off) return 0;
  std::map<SetKey, int> numbers;
  for (std::size_t i = 0; i < network.legs.size(); ++i) {
    const auto [it, inserted] =
        numbers.try_emplace(set_key(letter, i, network), static_cast<int>(numbers.size()) + 1);
    legs[i][category] = it->second;
  }
  return static_cast<int>(numbers.size());
}

void apply_control(const AllocationControl& control,
                   std::array<std::optional<int>, kCategories>& current,
                   std::array<int, kCategories>& counts) {
  for (int c = 0; c < kCategories; ++c) {
    const ControlField& field = control.fields[c];
    switch (field.kind) {
      case ControlField::Kind::NoChange:
        break;
      case ControlField::Kind::New:
        current[c] = ++counts[c];
        break;
      case ControlField::Kind::Reuse:
        assert(field.reuse >= 1 && field.reuse <= counts[c]);
        current[c] = field.reuse;
        break;
      case ControlField::Kind::Off:
        current[c] = std::nullopt;
        break;
    }
  }
}

/// True when, in one category, every coarse set is a union of fine sets: the fine parameter
/// of a leg determines its coarse parameter, and no fine parameter means no coarse one.
bool category_nests(const Allocation& coarse, const Allocation& fine, int category) {
  std::map<int, std::optional<int>> coarse_of_fine;
  for (std::size_t leg = 0; leg < fine.leg_count(); ++leg) {
    const auto f = fine.parameter(leg, category);
    const auto c = coarse.parameter(leg, category);
    if (!f) {
      if (c) return false;
      continue;
    }
    const auto [it, inserted] = coarse_of_fine.try_emplace(*f, c);
    if (!inserted && it->second != c) return false;
  }
  return true;
}

}  // namespace

std::optional<SchemeCode> SchemeCode::parse(std::string_view text) {
  text = trim_blanks(text);
  if (text.size() == 3) {
    std::array<AllocationLetter, 3> groups{};
    for (std::size_t g = 0; g < 3; ++g) {
      const auto letter = letter_from_char(text[g], false);
      if (!letter) return std::nullopt;
      groups[g] = *letter;
    }
    return from_group_letters(groups[0], groups[1], groups[2]);
  }
  if (text.size() == static_cast<std::size_t>(kCategories)) {
    SchemeCode code;
    for (int c = 0; c < kCategories; ++c) {
      const auto letter = letter_from_char(text[c], true);
      if (!letter) return std::nullopt;
      code.letters[c] = *letter;
    }
    return code;
  }
  return std::nullopt;
}

bool SchemeCode::is_group_code() const {
  for (int c = 0; c < kCategories; ++c) {
    if (letters[c] == AllocationLetter::Off) return false;
    for (int d = 0; d < c; ++d)
      if (kGroupOfCategory[d] == kGroupOfCategory[c] && letters[d] != letters[c]) return false;
  }
  return true;
}

std::string SchemeCode::to_string() const {
  std::string text;
  if (is_group_code()) {
    // S1, S2, S3 are the first categories of groups 1, 2, 3.
    for (int c = 0; c < 3; ++c) text += char_from_letter(letters[c]);
  } else {
    for (AllocationLetter letter : letters) text += char_from_letter(letter);
  }
  return text;
}

std::vector<SchemeCode> appendix1_schemes() {
  // Appendix 1 takes each letter X in turn: XXX, then X on group 1, 2, 3 alone against each
  // other letter Y on the remaining two groups (XYY..., YXY..., YYX...).
  std::vector<SchemeCode> schemes;
  for (AllocationLetter x : kGroupLetters) {
    schemes.push_back(from_group_letters(x, x, x));
    for (AllocationLetter y : kGroupLetters)
      if (y != x) schemes.push_back(from_group_letters(x, y, y));
    for (AllocationLetter y : kGroupLetters)
      if (y != x) schemes.push_back(from_group_letters(y, x, y));
    for (AllocationLetter y : kGroupLetters)
      if (y != x) schemes.push_back(from_group_letters(y, y, x));
  }
  return schemes;
}

std::vector<SchemeCode> all_group_schemes() {
  std::vector<SchemeCode> schemes;
  for (AllocationLetter g1 : kGroupLetters)
    for (AllocationLetter g2 : kGroupLetters)
      for (AllocationLetter g3 : kGroupLetters) schemes.push_back(from_group_letters(g1, g2, g3));
  return schemes;
}

Allocation::Allocation(std::vector<std::array<std::optional<int>, kCategories>> leg_parameters,
                       std::array<int, kCategories> counts)
    : legs_(std::move(leg_parameters)), counts_(counts) {}

int Allocation::total() const {
  return std::accumulate(counts_.begin(), counts_.end(), 0);
}

std::vector<std::size_t> Allocation::legs_using(int category, int number) const {
  std::vector<std::size_t> result;
  for (std::size_t i = 0; i < legs_.size(); ++i)
    if (legs_[i][category] == number) result.push_back(i);
  return result;
}

Allocation allocate(const SchemeCode& scheme, const Network& network) {
  LegParameters legs(network.legs.size());
  std::array<int, kCategories> counts{};
  for (int c = 0; c < kCategories; ++c)
    counts[c] = number_category(scheme.letters[c], c, network, legs);
  return Allocation(std::move(legs), counts);
}

Allocation allocate(const std::vector<AllocationControl>& controls, std::size_t leg_count) {
  LegParameters legs(leg_count);
  std::array<int, kCategories> counts{};
  std::array<std::optional<int>, kCategories> current{};
  std::size_t next = 0;
  for (std::size_t i = 0; i < leg_count; ++i) {
    for (; next < controls.size() && controls[next].before_leg == i; ++next)
      apply_control(controls[next], current, counts);
    assert(next == controls.size() || controls[next].before_leg > i);
    legs[i] = current;
  }
  // Controls after the last leg act on no leg: a parameter they would start has no
  // observation, so it is not part of the model.
  return Allocation(std::move(legs), counts);
}

bool is_constraint_of(const Allocation& coarse, const Allocation& fine) {
  if (coarse.leg_count() != fine.leg_count())
    throw std::invalid_argument("is_constraint_of: allocations of different networks");
  for (int c = 0; c < kCategories; ++c)
    if (!category_nests(coarse, fine, c)) return false;
  return true;
}

}  // namespace inertc
