#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "inertc/deck/allocation.hpp"
#include "inertc/deck/network.hpp"
#include "support/thesis_network.hpp"
#include "support/thesis_tables.hpp"

using namespace inertc;
using inertc::test::add_leg;
using inertc::test::table2_network;

namespace {

using Numbers = std::vector<std::optional<int>>;

/// The parameter numbers of one category, leg by leg.
Numbers numbers_of(const Allocation& allocation, int category) {
  Numbers numbers;
  for (std::size_t i = 0; i < allocation.leg_count(); ++i)
    numbers.push_back(allocation.parameter(i, category));
  return numbers;
}

Numbers all(std::initializer_list<int> values) {
  return Numbers(values.begin(), values.end());
}

/// Four runs on two days, legs interleaved in the deck; leg 4 (index 3) starts after midnight,
/// but its day is its run's day, 3/21.
Network small_network() {
  Network n;
  add_leg(n, 11, {1981, 3, 21}, Direction::North);
  add_leg(n, 10, {1981, 3, 21}, Direction::North);
  add_leg(n, 11, {1981, 3, 21}, Direction::South);
  add_leg(n, 10, {1981, 3, 22}, Direction::South);
  add_leg(n, 12, {1981, 3, 22}, Direction::North);
  add_leg(n, 12, {1981, 3, 22}, Direction::South);
  add_leg(n, 13, {1981, 3, 22}, Direction::East);
  add_leg(n, 13, {1981, 3, 22}, Direction::West);
  return n;
}

SchemeCode code(const std::string& text) {
  const auto parsed = SchemeCode::parse(text);
  REQUIRE(parsed);
  return *parsed;
}

ControlField field(ControlField::Kind kind, int reuse = 0) {
  return ControlField{kind, reuse};
}

}  // namespace

TEST_CASE("Scheme codes parse and print", "[allocation]") {
  const SchemeCode dca = code("DCA");
  // Group 1 S1 S4, group 2 S2 S5 S7 S8, group 3 S3 S6 S9 (§4.3.1).
  CHECK(dca == code("DCADCACCA"));
  CHECK(dca.is_group_code());
  CHECK(dca.to_string() == "DCA");
  CHECK(dca.letters[3] == AllocationLetter::D);
  CHECK(dca.letters[7] == AllocationLetter::C);
  CHECK(dca.letters[8] == AllocationLetter::A);

  const SchemeCode mixed = code("ABCDEF-AB");
  CHECK_FALSE(mixed.is_group_code());
  CHECK(mixed.to_string() == "ABCDEF-AB");
  CHECK(mixed.letters[6] == AllocationLetter::Off);
  // Every category off but alike within groups is still not a group code.
  CHECK(code("---------").to_string() == "---------");
  CHECK(code("AAAAAAAA-").to_string() == "AAAAAAAA-");
  CHECK(code(" BAA ") == code("BAA"));

  for (const char* bad : {"", "AB", "ABCD", "abc", "AAG", "A-A", "AAAAAAAA", "AAAAAAAAAA",
                          "AAAAAAAAX", "AA A", "AAAAA AAA"})
    CHECK_FALSE(SchemeCode::parse(bad));
}

TEST_CASE("Every group code round-trips", "[allocation]") {
  const auto schemes = all_group_schemes();
  REQUIRE(schemes.size() == 216);
  CHECK(schemes.front().to_string() == "AAA");
  CHECK(schemes[1].to_string() == "AAB");
  CHECK(schemes.back().to_string() == "FFF");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    const std::string text = schemes[i].to_string();
    CHECK(SchemeCode::parse(text) == schemes[i]);
    if (i > 0) CHECK(schemes[i - 1].to_string() < text);
    seen.insert(text);
  }
  CHECK(seen.size() == 216);
}

TEST_CASE("ALL96 is Appendix 1 in order", "[allocation]") {
  const auto schemes = appendix1_schemes();
  const auto rows = test::read_appendix1();
  REQUIRE(rows.size() == 96);
  REQUIRE(schemes.size() == 96);
  std::set<std::string> distinct;
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    const std::string text = schemes[i].to_string();
    CHECK(rows[i].number == static_cast<int>(i) + 1);
    CHECK(text == rows[i].code);
    CHECK(std::set<char>(text.begin(), text.end()).size() <= 2);
    distinct.insert(text);
  }
  CHECK(distinct.size() == 96);
}

TEST_CASE("Each letter allocates by leg, run, direction-day, day, direction, all", "[allocation]") {
  const Network n = small_network();
  // S1 A, S2 B, S3 C, S4 D, S5 E, S6 F, S7 off, S8 A, S9 B. Numbers counted by hand, in deck
  // order of first appearance.
  const Allocation a = allocate(code("ABCDEF-AB"), n);
  REQUIRE(a.leg_count() == 8);
  CHECK(numbers_of(a, 0) == all({1, 2, 3, 4, 5, 6, 7, 8}));
  CHECK(numbers_of(a, 1) == all({1, 2, 1, 2, 3, 3, 4, 4}));
  CHECK(numbers_of(a, 2) == all({1, 1, 2, 2, 3, 4, 5, 6}));
  CHECK(numbers_of(a, 3) == all({1, 1, 1, 1, 2, 2, 2, 2}));
  CHECK(numbers_of(a, 4) == all({1, 1, 2, 2, 1, 2, 3, 4}));
  CHECK(numbers_of(a, 5) == all({1, 1, 1, 1, 1, 1, 1, 1}));
  CHECK(numbers_of(a, 6) == Numbers(8, std::nullopt));
  CHECK(numbers_of(a, 7) == numbers_of(a, 0));
  CHECK(numbers_of(a, 8) == numbers_of(a, 1));
  const std::array<int, kCategories> counts{8, 4, 6, 2, 4, 1, 0, 8, 4};
  for (int c = 0; c < kCategories; ++c) CHECK(a.count(c) == counts[c]);
  CHECK(a.total() == 37);
  CHECK(a.legs_using(1, 2) == std::vector<std::size_t>{1, 3});
  CHECK(a.legs_using(4, 1) == std::vector<std::size_t>{0, 1, 4});
  CHECK(a.legs_using(6, 1).empty());
}

TEST_CASE("*AL* controls start, reuse and switch off parameters", "[allocation]") {
  using K = ControlField::Kind;
  AllocationControl first;
  for (auto& f : first.fields) f = field(K::New);
  first.fields[2] = field(K::Off);
  first.before_leg = 0;
  AllocationControl second;
  second.fields[0] = field(K::New);
  second.fields[1] = field(K::Off);
  second.fields[2] = field(K::New);
  second.before_leg = 2;
  AllocationControl third;  // a second record before the same leg
  third.fields[3] = field(K::New);
  third.before_leg = 2;
  AllocationControl fourth;
  fourth.fields[0] = field(K::Reuse, 1);
  fourth.fields[1] = field(K::New);
  fourth.fields[2] = field(K::Reuse, 1);
  fourth.before_leg = 4;
  AllocationControl trailing;  // after the last leg: acts on nothing
  trailing.fields[4] = field(K::New);
  trailing.before_leg = 5;

  const Allocation a = allocate({first, second, third, fourth, trailing}, 5);
  const auto none = std::optional<int>{};
  CHECK(numbers_of(a, 0) == all({1, 1, 2, 2, 1}));
  CHECK(numbers_of(a, 1) == Numbers{1, 1, none, none, 2});
  CHECK(numbers_of(a, 2) == Numbers{none, none, 1, 1, 1});
  CHECK(numbers_of(a, 3) == all({1, 1, 2, 2, 2}));
  for (int c = 4; c < kCategories; ++c) CHECK(numbers_of(a, c) == all({1, 1, 1, 1, 1}));
  const std::array<int, kCategories> counts{2, 2, 1, 2, 1, 1, 1, 1, 1};
  for (int c = 0; c < kCategories; ++c) CHECK(a.count(c) == counts[c]);
  CHECK(a.total() == 12);
  CHECK(a.legs_using(0, 1) == std::vector<std::size_t>{0, 1, 4});
}

TEST_CASE("Table 2 network: parameter counts match Appendix 1's degrees of freedom",
          "[allocation]") {
  const Network n = table2_network();
  REQUIRE(n.legs.size() == 36);
  REQUIRE(n.day_count() == 9);
  REQUIRE(n.direction_day_count() == 18);
  REQUIRE(n.direction_count() == 4);
  const auto rows = test::read_appendix1();
  // All 96 adjustments share the observations and the nine fixed coordinates, so DF differs
  // only by the number of system parameters; FFF has 9 of them.
  int df_fff = 0;
  for (const auto& row : rows)
    if (row.code == "FFF") df_fff = row.df;
  REQUIRE(df_fff == 1269);
  for (const auto& row : rows) {
    INFO(row.number << " " << row.code);
    CHECK(allocate(code(row.code), n).total() == 9 + df_fff - row.df);
  }
  CHECK(allocate(code("AAA"), n).total() == 324);
}

TEST_CASE("Table 2 network: the nestings are the arrows of Figure 2", "[allocation]") {
  const Network n = table2_network();
  // Figure 2: fine -> coarse, the coarse allocation a constraint of the fine one.
  const std::set<std::pair<char, char>> valid{{'A', 'B'}, {'A', 'C'}, {'A', 'D'}, {'A', 'E'},
                                              {'A', 'F'}, {'B', 'D'}, {'B', 'F'}, {'C', 'D'},
                                              {'C', 'E'}, {'C', 'F'}, {'D', 'F'}, {'E', 'F'}};
  const std::string letters = "ABCDEF";
  int accepted = 0;
  for (char fine : letters) {
    for (char coarse : letters) {
      INFO(fine << " -> " << coarse);
      const bool expected = fine == coarse || valid.count({fine, coarse}) == 1;
      // Whole schemes, and one group varied with the others held (Appendix 2 style).
      const Allocation f = allocate(code(std::string(3, fine)), n);
      const Allocation c = allocate(code(std::string(3, coarse)), n);
      CHECK(is_constraint_of(c, f) == expected);
      const Allocation f1 = allocate(code(std::string{fine} + "DB"), n);
      const Allocation c1 = allocate(code(std::string{coarse} + "DB"), n);
      CHECK(is_constraint_of(c1, f1) == expected);
      if (fine != coarse && expected) ++accepted;
    }
  }
  CHECK(accepted == 12);
  // Varying two groups in opposite directions is no nesting.
  CHECK_FALSE(is_constraint_of(allocate(code("BAA"), n), allocate(code("ABA"), n)));
}

TEST_CASE("Leaving a category out is a constraint; bringing one in is not", "[allocation]") {
  const Network n = small_network();
  const Allocation full = allocate(code("AAAAAAAAA"), n);
  const Allocation without_s3 = allocate(code("AA-AAAAAA"), n);
  CHECK(is_constraint_of(without_s3, full));
  CHECK_FALSE(is_constraint_of(full, without_s3));
  CHECK(is_constraint_of(allocate(code("FF-FFFFFF"), n), full));
  CHECK_THROWS_AS(is_constraint_of(full, allocate(code("AAA"), table2_network())),
                  std::invalid_argument);
}
