#include "inertc/report/listing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "inertc/report/format.hpp"

namespace inertc {

std::string_view section_title(Section section) {
  switch (section) {
    case Section::Summary:
      return "SUMMARY";
    case Section::DeckSummary:
      return "DECK SUMMARY";
    case Section::ParameterAllocation:
      return "PARAMETER ALLOCATION";
    case Section::Reordering:
      return "REORDERING";
    case Section::Iterations:
      return "ITERATIONS";
    case Section::Statistics:
      return "STATISTICS";
    case Section::AdjustedPositions:
      return "ADJUSTED POSITIONS";
    case Section::SystemParameters:
      return "SYSTEM PARAMETERS";
    case Section::Residuals:
      return "RESIDUALS";
    case Section::LengthAccuracies:
      return "LENGTH RELATIVE ACCURACIES";
    case Section::Correlations:
      return "CORRELATIONS OF THE SYSTEM PARAMETERS";
    case Section::Study:
      return "ALLOCATION STUDY";
    case Section::SurveyPlan:
      return "SURVEY PLAN";
    case Section::VarianceComponents:
      return "VARIANCE COMPONENTS";
    case Section::BlunderDetection:
      return "BLUNDER DETECTION AT THE READING";
    case Section::Reliability:
      return "RELIABILITY OF THE READINGS";
    case Section::End:
      return "END";
  }
  return "?";
}

namespace {
// Page heading columns: program and version, the title centred, date, time and page number.
constexpr int kProgramColumns = 20;
constexpr int kDateColumns = 36;
constexpr int kTitleColumns = Listing::kWidth - kProgramColumns - kDateColumns;
// The most lines a table heading may take, so that a page still holds rows below it.
constexpr int kMinimumBodyLines = 10;

std::string_view without_trailing_blanks(std::string_view text) {
  const auto last = text.find_last_not_of(' ');
  return last == std::string_view::npos ? std::string_view{} : text.substr(0, last + 1);
}
}  // namespace

Listing::Listing(std::ostream& out, PageHeading heading, int lines_per_page)
    : out_(out), heading_(std::move(heading)), lines_per_page_(lines_per_page) {
  if (lines_per_page_ < kHeadingLines + kMinimumBodyLines)
    throw std::invalid_argument(fmt::format("a listing page needs at least {} lines, not {}",
                                            kHeadingLines + kMinimumBodyLines, lines_per_page));
}

void Listing::section(Section section) {
  if (skipped_.count(section) != 0 || (!printed_.empty() && *printed_.rbegin() >= section))
    throw std::logic_error(
        fmt::format("listing section {} out of order", static_cast<int>(section)));
  printed_.insert(section);
  end_table();
  const std::string heading =
      fmt::format("{:>2}. {}", static_cast<int>(section), section_title(section));
  keep(8);  // the heading, its rule and the first lines of the section stay together
  line();
  line(heading);
  const std::size_t indent = heading.find_first_not_of(' ');
  line(std::string(indent, ' ') + std::string(heading.size() - indent, '='));
  line();
}

void Listing::subsection(std::string_view number, std::string_view title) {
  end_table();
  const std::string heading = fmt::format("{:>2}. {}", number, title);
  keep(8);  // as section(): the heading stays with the first lines below it
  line();
  line(heading);
  const std::size_t indent = heading.find_first_not_of(' ');
  line(std::string(indent, ' ') + std::string(heading.size() - indent, '='));
  line();
}

void Listing::skip(Section section, std::string reason) {
  if (printed_.count(section) != 0)
    throw std::logic_error(
        fmt::format("listing section {} both printed and skipped", static_cast<int>(section)));
  skipped_.emplace(section, std::move(reason));
}

void Listing::line(std::string_view text) {
  // Page counting relies on one emit() per printed line: newlines and overlong lines are
  // broken here, never passed on.
  const auto newline = text.find('\n');
  if (newline != std::string_view::npos) {
    line(text.substr(0, newline));
    line(text.substr(newline + 1));
    return;
  }
  if (text.size() <= static_cast<std::size_t>(kWidth)) {
    emit(text);
    return;
  }
  // An overlong line breaks at its last blank within the width, and goes on indented two
  // columns past its own indentation: a heading or a sentence is never cut inside a word, a
  // table row never inside a number. Only a run of kWidth columns without a blank is cut.
  const std::size_t indent = std::min(text.find_first_not_of(' '), std::size_t{kWidth / 4});
  const std::string continuation(indent + 2, ' ');
  std::string rest;
  std::string_view left = text;
  while (left.size() > static_cast<std::size_t>(kWidth)) {
    std::size_t cut = left.rfind(' ', kWidth);
    const std::size_t start = left.find_first_not_of(' ');
    if (cut == std::string_view::npos || cut <= start) cut = kWidth;
    emit(left.substr(0, cut));
    const std::size_t next = left.find_first_not_of(' ', cut);
    if (next == std::string_view::npos) return;
    rest = continuation + std::string(left.substr(next));
    left = rest;
  }
  emit(left);
}

void Listing::keep(int lines) {
  if (page_ > 0 && line_on_page_ + lines > lines_per_page_) new_page();
}

void Listing::new_page() {
  if (!at_top_of_page()) line_on_page_ = lines_per_page_;
}

void Listing::begin_table(std::vector<std::string> heading) {
  if (static_cast<int>(heading.size()) > lines_per_page_ - kHeadingLines - kMinimumBodyLines / 2)
    throw std::logic_error("listing table heading longer than a page allows");
  keep(static_cast<int>(heading.size()) + 3);
  for (const std::string& text : heading) line(text);
  table_heading_ = std::move(heading);
}

void Listing::end_table() {
  table_heading_.clear();
}

bool Listing::at_top_of_page() const {
  return page_ == 0 || line_on_page_ <= body_start_;
}

void Listing::emit(std::string_view text) {
  text = without_trailing_blanks(text);
  if (page_ == 0 || line_on_page_ >= lines_per_page_) {
    if (text.empty()) return;  // no page starts with a blank line
    start_page();
  }
  if (text.empty() && at_top_of_page()) return;
  out_ << text << '\n';
  ++line_on_page_;
}

void Listing::start_page() {
  if (page_ > 0) out_ << '\f';
  ++page_;
  const std::string program = heading_.program + " " + heading_.version;
  const std::string when =
      fmt::format("{}   PAGE {:>4}", utc_date_time(heading_.utc_seconds), page_);
  const std::string_view title = std::string_view(heading_.title).substr(0, kTitleColumns - 2);
  const std::string first = fmt::format("{:<{}}{:^{}}{:>{}}", program, kProgramColumns, title,
                                        kTitleColumns, when, kDateColumns);
  out_ << without_trailing_blanks(first) << '\n' << std::string(kWidth, '-') << "\n\n";
  line_on_page_ = kHeadingLines;
  for (const std::string& text : table_heading_) {
    out_ << without_trailing_blanks(text) << '\n';
    ++line_on_page_;
  }
  body_start_ = line_on_page_;
}

}  // namespace inertc
