#pragma once
// Edits of deck text for tests: records removed, an `*AS*` replaced by the `*AL*` records that
// spell out an allocation, cards inserted (options among them). Test support only.

#include <array>
#include <catch2/catch.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "support/deck_cards.hpp"
#include "support/text_files.hpp"

namespace inertc::test {

inline std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

inline bool is_record(const std::string& line, const char* code) {
  return line.size() >= 10 && line.compare(6, 4, code) == 0;
}

struct ControlCards {
  std::vector<std::string> cards;  ///< one per leg, empty where nothing changes
  int reuses = 0;                  ///< fields that go back to an earlier parameter
};

// The `*AL*` fields that reproduce `allocation`: NEW where a parameter first appears, its
// number k where a leg goes back to an earlier one, OFF where the category is not used, blank
// where the leg keeps the previous leg's parameter. Requires parameters numbered in order of
// first use (as allocate() numbers them).
inline ControlCards controls_for(const Allocation& allocation) {
  ControlCards out;
  std::array<std::optional<int>, kCategories> previous{};
  std::array<int, kCategories> highest{};
  for (std::size_t leg = 0; leg < allocation.leg_count(); ++leg) {
    std::array<std::string, kCategories> fields;
    bool any = false;
    for (int c = 0; c < kCategories; ++c) {
      const std::optional<int> p = allocation.parameter(leg, c);
      if (leg > 0 && p == previous[c]) continue;
      any = true;
      if (!p) {
        fields[c] = "OFF";
      } else if (*p == highest[c] + 1) {
        fields[c] = "NEW";
        ++highest[c];
      } else {
        REQUIRE(*p <= highest[c]);
        fields[c] = std::to_string(*p);
        ++out.reuses;
      }
      previous[c] = p;
    }
    std::array<std::string_view, kCategories> views;
    for (int c = 0; c < kCategories; ++c) views[c] = fields[c];
    out.cards.push_back(any ? control(views) : "");
  }
  return out;
}

// The deck text with its `*AS*` replaced by `*AL*` records before the legs.
inline std::string with_controls(const std::string& text, const ControlCards& controls) {
  std::vector<std::string> out;
  std::size_t leg = 0;
  for (const std::string& line : lines_of(text)) {
    if (is_record(line, "*AS*")) continue;
    if (is_record(line, "*LG*")) {
      REQUIRE(leg < controls.cards.size());
      if (!controls.cards[leg].empty()) out.push_back(controls.cards[leg]);
      ++leg;
    }
    out.push_back(line);
  }
  REQUIRE(leg == controls.cards.size());
  return joined(out);
}

// The deck text with its `*AS*` code replaced.
inline std::string with_scheme(const std::string& text, const std::string& code) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text))
    out.push_back(is_record(line, "*AS*") ? scheme(code) : line);
  return joined(out);
}

// The deck text with cards inserted after its `*AS*`.
inline std::string after_scheme(const std::string& text, const std::vector<std::string>& cards) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text)) {
    out.push_back(line);
    if (is_record(line, "*AS*")) out.insert(out.end(), cards.begin(), cards.end());
  }
  return joined(out);
}

// The deck text without the records of one code.
inline std::string without_records(const std::string& text, const char* code) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text))
    if (!is_record(line, code)) out.push_back(line);
  return joined(out);
}

// The deck text with an `*OP*` card of `options` after its `*AA*` title.
inline std::string with_options(const std::string& text, const std::string& options) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(text)) {
    out.push_back(line);
    if (is_record(line, "*AA*")) out.push_back("      *OP*" + options);
  }
  return joined(out);
}

}  // namespace inertc::test
