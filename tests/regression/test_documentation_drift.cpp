// Documentation that cannot drift: every command-line option of both programs (from their own
// --help) in its man page and in the README's option table, and no option there that --help
// lacks; every *OP* key the deck reader takes (option_keys()) and every *ST* token in
// inertc-deck(5) and data/DECK-FORMAT.md; every listing section 0-16 (section_title(), the
// listing's own headings) in inertc(1), the README and docs/LISTING.md.
#include <catch2/catch.hpp>
#include <cctype>
#include <regex>
#include <set>
#include <string>

#include "inertc/deck/options.hpp"
#include "inertc/report/listing.hpp"
#include "support/run_process.hpp"

using inertc::test::read_file;
using inertc::test::run_process;

namespace {

std::string source_file(const std::string& path) {
  return read_file(std::string(INERTC_SOURCE_DIR) + "/" + path);
}

/// The long options that `--help` lists at the start of its lines.
std::set<std::string> help_options(const std::string& command) {
  const auto help = run_process(command + " --help");
  REQUIRE(help.exit_code == 0);
  std::set<std::string> options;
  const std::regex option(R"((?:^|\n)\s+(?:-\w,\s*)?(--[a-z][a-z0-9-]*))");
  for (std::sregex_iterator i(help.out.begin(), help.out.end(), option), end; i != end; ++i)
    options.insert((*i)[1]);
  REQUIRE(options.size() > 5);
  return options;
}

/// Roff without its font changes and escapes, the words run together with single blanks: the
/// text as `man` shows it, near enough to find phrases in.
std::string plain_roff(const std::string& page) {
  std::string text = std::regex_replace(page, std::regex(R"(\\f[BIRP])"), "");
  text = std::regex_replace(text, std::regex(R"(\\-)"), "-");
  text = std::regex_replace(text, std::regex(R"(\\&)"), "");
  text =
      std::regex_replace(text, std::regex(R"((^|\n)\.(B|I|BR|IR|RB|RI|BI|IB|TP|PP|IP) ?)"), "$1");
  return text;
}

/// Blanks and line ends as one blank, lower case: prose wrapped anywhere reads as one line.
std::string flattened(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const char d = std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
    if (d == ' ' && !out.empty() && out.back() == ' ') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(d)));
  }
  return out;
}

/// The options of the README's table (rows "| `--option ...` |") between two headings.
std::set<std::string> readme_table_options(const std::string& from, const std::string& to) {
  const std::string readme = source_file("README.md");
  const auto begin = readme.find(from);
  REQUIRE(begin != std::string::npos);
  const auto end = readme.find(to, begin);
  REQUIRE(end != std::string::npos);
  const std::string part = readme.substr(begin, end - begin);
  std::set<std::string> options;
  const std::regex row(R"((?:^|\n)\| `(--[a-z][a-z0-9-]*))");
  for (std::sregex_iterator i(part.begin(), part.end(), row), e; i != e; ++i)
    options.insert((*i)[1]);
  return options;
}

void check_options(const std::string& command, const std::string& page,
                   const std::set<std::string>& readme_options) {
  const std::set<std::string> options = help_options(command);
  const std::string man = plain_roff(source_file("docs/man/" + page));
  for (const std::string& option : options) {
    INFO(page << " documents " << option << " of --help");
    CHECK(man.find(option) != std::string::npos);
    INFO("the README's table has a row for " << option);
    CHECK(readme_options.count(option) == 1);
  }
  for (const std::string& option : readme_options) {
    INFO("the README's table has " << option << ", which --help does not list");
    CHECK(options.count(option) == 1);
  }
}

/// The words of the first cells of a Markdown table's rows (`| `SDLAT`, `SDLON` | ...`).
std::set<std::string> first_cell_words(const std::string& text) {
  std::set<std::string> words;
  const std::regex row(R"((?:^|\n)\| ([^|\n]*)\|)");
  const std::regex word(R"(`([A-Z][A-Z0-9]*)`)");
  for (std::sregex_iterator i(text.begin(), text.end(), row), e; i != e; ++i) {
    const std::string cell = (*i)[1];
    for (std::sregex_iterator w(cell.begin(), cell.end(), word), f; w != f; ++w)
      words.insert((*w)[1]);
  }
  return words;
}

/// The words of the tags (the line after `.TP`) of a man page's subsection `.SS title`.
std::set<std::string> tagged_words(const std::string& page, const std::string& title) {
  const auto begin = page.find(".SS " + title);
  REQUIRE(begin != std::string::npos);
  const auto end = page.find("\n.S", begin + 1);
  const std::string part = page.substr(begin, end - begin);
  std::set<std::string> words;
  const std::regex tag(R"(\.TP\n([^\n]*))");
  const std::regex word(R"([A-Z][A-Z0-9]*)");
  for (std::sregex_iterator i(part.begin(), part.end(), tag), e; i != e; ++i) {
    const std::string line = (*i)[1];
    for (std::sregex_iterator w(line.begin(), line.end(), word), f; w != f; ++w)
      words.insert((*w)[0]);
  }
  return words;
}

}  // namespace

TEST_CASE("every option of inertc --help is in inertc(1) and the README's table, and no other",
          "[man][docs]") {
  check_options(inertc::test::kInertcCommand, "inertc.1",
                readme_table_options("### `inertc`: the adjustment", "### Results for other"));
}

TEST_CASE("every option of inertc-sim --help is in inertc-sim(1) and the README's table",
          "[man][docs]") {
  check_options(std::string("'") + INERTC_SIM_EXE + "'", "inertc-sim.1",
                readme_table_options("### `inertc-sim`: simulated decks", "### Speed"));
}

TEST_CASE("every *OP* key has its entry in inertc-deck(5) and data/DECK-FORMAT.md", "[man][docs]") {
  const std::set<std::string> page =
      tagged_words(source_file("docs/man/inertc-deck.5"), "Options (*OP*)");
  const std::string guide = source_file("data/DECK-FORMAT.md");
  const auto options = guide.find("### Options (`*OP*`)");
  REQUIRE(options != std::string::npos);
  const std::set<std::string> table =
      first_cell_words(guide.substr(options, guide.find("\n### ", options + 1) - options));
  REQUIRE(inertc::option_keys().size() >= 22);
  for (const std::string& key : inertc::option_keys()) {
    INFO("the key " << key << " has an entry");
    CHECK(page.count(key) == 1);
    CHECK(table.count(key) == 1);
  }
}

TEST_CASE("every *ST* token is in inertc-deck(5) and data/DECK-FORMAT.md", "[man][docs]") {
  const std::string page = plain_roff(source_file("docs/man/inertc-deck.5"));
  const std::string guide = source_file("data/DECK-FORMAT.md");
  for (const char* token : {"ALL96", "ALL216", "SEARCH", "EXHAUSTIVE"}) {
    INFO("the *ST* token " << token << " is documented");
    CHECK(std::regex_search(page, std::regex(std::string("\\b") + token + "\\b")));
    CHECK(std::regex_search(guide, std::regex(std::string("\\b") + token + "\\b")));
  }
}

TEST_CASE("every listing section 0-16 is named in inertc(1), the README and docs/LISTING.md",
          "[man][docs]") {
  const std::string man = flattened(plain_roff(source_file("docs/man/inertc.1")));
  const std::string readme = flattened(source_file("README.md"));
  const std::string listing = source_file("docs/LISTING.md");
  for (int k = 0; k <= static_cast<int>(inertc::Section::End); ++k) {
    const std::string title =
        flattened(std::string(inertc::section_title(static_cast<inertc::Section>(k))));
    // "4 iterations" or "11 the allocation study" in the prose of the page and the README.
    const std::regex prose("(^|[ ,(])" + std::to_string(k) + " (the )?" + title + "\\b");
    INFO("section " << k << ", " << title);
    CHECK(std::regex_search(man, prose));
    CHECK(std::regex_search(readme, prose));
    // "4. **Iterations**" in the listing's own description.
    const std::regex heading("(^|\\n)" + std::to_string(k) + "\\. \\*\\*" + title + "\\b",
                             std::regex::icase);
    CHECK(std::regex_search(listing, heading));
  }
  // The drift the old pages had: the end is section 16, nothing else.
  CHECK(man.find("12 the end") == std::string::npos);
  CHECK(readme.find("15 the end") == std::string::npos);
}
