#pragma once
/// \file listing.hpp
/// The printed listing (docs/LISTING.md): a paginated printer for a 132-column line printer,
/// and the writers of the sections that need only the deck (1 deck summary, 2 parameter
/// allocation, 12 end). Every other section is a free function `write_xxx(Listing&, ...)` that
/// opens its section with Listing::section() and prints lines; write_listing()
/// (listing_adjustment.hpp) calls them in order from its section table, which also says when
/// a section is left out and why (Listing::skip(), listed by the end).

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/deck.hpp"
#include "inertc/deck/version.hpp"

namespace inertc {

/// The sections of the listing, numbered and ordered as in docs/LISTING.md.
enum class Section {
  Summary = 0,
  DeckSummary = 1,
  ParameterAllocation = 2,
  Reordering = 3,
  Iterations = 4,
  Statistics = 5,
  AdjustedPositions = 6,
  SystemParameters = 7,
  Residuals = 8,
  LengthAccuracies = 9,
  Correlations = 10,
  Study = 11,
  VarianceComponents = 12,
  BlunderDetection = 13,
  Reliability = 14,
  SurveyPlan = 15,
  End = 16,
};

/// The heading printed for a section ("DECK SUMMARY", ...).
[[nodiscard]] std::string_view section_title(Section section);

/// What every page heading shows besides the page number.
struct PageHeading {
  std::string title;             ///< the deck's `*AA*` title
  std::int64_t utc_seconds = 0;  ///< the run's date and time (see run_time.hpp)
  std::string program = "INERTC";
  std::string version{kVersion};
};

/// A paginated listing. Pages hold a fixed number of lines, the three heading lines included;
/// every page after the first begins with a form feed; the heading of a page is written with
/// its first line, so a listing never ends with an empty page. Lines carry no trailing blanks.
class Listing {
 public:
  static constexpr int kWidth = 132;        ///< columns of the line printer
  static constexpr int kLinesPerPage = 60;  ///< 6 lines per inch on 11-inch paper, less margins
  static constexpr int kHeadingLines = 3;   ///< heading, rule, blank

  /// Throws std::invalid_argument when a page could not hold a heading and a few lines.
  Listing(std::ostream& out, PageHeading heading, int lines_per_page = kLinesPerPage);

  /// Opens a section: its number and title, underlined. Sections must come in increasing
  /// order and not be skipped as well (std::logic_error otherwise: a bug, not a deck error).
  void section(Section section);
  /// Opens a headed part of the section opened last, numbered after it ("13A"): printed only
  /// with its section, and so never in section 16's list of sections not printed.
  void subsection(std::string_view number, std::string_view title);
  /// Records that a section is left out and why; write_end() lists these.
  void skip(Section section, std::string reason);
  /// One line; a longer line than kWidth breaks at its last blank within the width and
  /// continues on the next line, indented two columns more (only a run of kWidth columns without
  /// a blank is cut), nothing is lost, and a newline in `text` starts a new line. A blank line at
  /// the top of a page is dropped.
  void line(std::string_view text = {});
  /// Starts a new page unless `lines` more lines still fit on this one (keeps a heading with
  /// the lines that follow it).
  void keep(int lines);
  /// Starts a new page, unless nothing has been written on this one yet.
  void new_page();
  /// Prints a table's column headings and repeats them at the top of every page until
  /// end_table(), so that a long table continues over pages.
  void begin_table(std::vector<std::string> heading);
  void end_table();

  [[nodiscard]] int page() const { return page_; }
  [[nodiscard]] const std::map<Section, std::string>& skipped() const { return skipped_; }

 private:
  void emit(std::string_view text);
  void start_page();
  [[nodiscard]] bool at_top_of_page() const;

  std::ostream& out_;
  PageHeading heading_;
  int lines_per_page_;
  int page_ = 0;
  int line_on_page_ = 0;  ///< lines written on the current page, heading included
  int body_start_ = 0;    ///< line_on_page_ just after the heading (and any table heading)
  std::vector<std::string> table_heading_;
  std::set<Section> printed_;
  std::map<Section, std::string> skipped_;
};

/// Section 1: records read by type, the network's counts, the options in force (defaults
/// marked). With PRINT=ECHO and `deck_text` given, the cards follow, numbered by line.
void write_deck_summary(Listing& listing, const Deck& deck, std::string_view deck_text = {});

/// Section 2: the allocation scheme, the parameters per category S1..S9 (thesis eq. 3.2,
/// §4.3.1) and, leg by leg, the parameter number each category uses.
void write_allocation(Listing& listing, const Deck& deck);

/// An allocation letter with its meaning as section 2 prints it ("D  ONE SET PER DAY"); the
/// HTML page's section 2 shows the same words.
[[nodiscard]] std::string_view allocation_letter_words(AllocationLetter letter);

/// Everything `inertc --check` prints before the end: sections 1 and 2; 3-11 skipped.
void write_check_sections(Listing& listing, const Deck& deck, std::string_view deck_text = {});

/// Section 12: the sections not printed and why, `notes` on what else the run made or skipped
/// (the plots of `--plots`; printed only when there are any), the number of adjustments run,
/// the processor time in seconds (none when SOURCE_DATE_EPOCH is set, so that the listing is
/// reproducible, which the listing then says), and `END OF INERTC`.
void write_end(Listing& listing, int adjustments, std::optional<double> processor_seconds,
               const std::vector<std::string>& notes = {});

}  // namespace inertc
