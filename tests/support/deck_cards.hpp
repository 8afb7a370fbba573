#pragma once
// Card images for hand-written test decks: each function places its fields in the columns of
// data/DECK-FORMAT.md, so that a test deck reads as a list of records. Test support only.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace inertc::test {

/// An 80-column card being filled in.
class CardText {
 public:
  explicit CardText(std::string_view code) { at(7, code); }
  /// Writes text starting at 1-based column `column`.
  CardText& at(int column, std::string_view text) {
    if (text.size() + column - 1 > image_.size()) image_.resize(text.size() + column - 1, ' ');
    image_.replace(static_cast<std::size_t>(column - 1), text.size(), text);
    return *this;
  }
  /// Writes text right-justified in columns first..last.
  CardText& right(int last, std::string_view text) {
    return at(last - static_cast<int>(text.size()) + 1, text);
  }
  CardText& right(int last, int number) { return right(last, std::to_string(number)); }
  /// The card with trailing blanks removed (the reader pads).
  [[nodiscard]] std::string str() const {
    const auto end = image_.find_last_not_of(' ');
    return image_.substr(0, end + 1);
  }

 private:
  std::string image_ = std::string(80, ' ');
};

inline std::string title(std::string_view text) {
  return CardText("*AA*").at(11, text).str();
}

inline std::string datum(std::string_view name, std::string_view a_mm, std::string_view inv_f) {
  return CardText("*13*").at(11, name).right(60, a_mm).at(61, inv_f).str();
}

inline std::string options(std::string_view tokens) {
  return CardText("*OP*").at(11, tokens).str();
}

/// `*80*`: angles as on the card (DDMMSSsssss, DDDMMSSsssss), elevation right-justified.
inline std::string station(int ssn, std::string_view name, std::string_view lat, char ns,
                           std::string_view lon, char ew, std::string_view elevation) {
  return CardText("*80*")
      .right(14, ssn)
      .at(15, name)
      .at(45, lat)
      .at(56, std::string(1, ns))
      .at(57, lon)
      .at(69, std::string(1, ew))
      .right(76, elevation)
      .str();
}

inline std::string held(int ssn, std::string_view sd_lat = "", std::string_view sd_lon = "",
                        std::string_view sd_elev = "") {
  return CardText("*FX*")
      .right(14, ssn)
      .right(24, sd_lat)
      .right(34, sd_lon)
      .right(44, sd_elev)
      .str();
}

inline std::string leg(int number, int run, std::string_view date, char direction,
                       std::string_view remark = "") {
  return CardText("*LG*")
      .right(14, number)
      .right(18, run)
      .at(19, date)
      .at(27, std::string(1, direction))
      .at(28, remark)
      .str();
}

inline std::string reading(std::string_view code, int ssn, std::string_view time,
                           std::string_view lat, char ns, std::string_view lon, char ew,
                           std::string_view elevation, std::string_view remark = "") {
  return CardText(code)
      .right(14, ssn)
      .at(15, time)
      .at(24, lat)
      .at(35, std::string(1, ns))
      .at(36, lon)
      .at(48, std::string(1, ew))
      .right(57, elevation)
      .at(58, remark)
      .str();
}

inline std::string scheme(std::string_view code) {
  return CardText("*AS*").at(11, code).str();
}

/// `*AL*`: the nine fields S1..S9 left-justified in columns 11-15, 16-20, ...
inline std::string control(const std::array<std::string_view, 9>& fields) {
  CardText card("*AL*");
  for (int c = 0; c < 9; ++c) card.at(11 + 5 * c, fields[static_cast<std::size_t>(c)]);
  return card.str();
}

inline std::string weight(int category, std::string_view number, std::string_view value,
                          std::string_view sd) {
  return CardText("*PW*")
      .right(11, category)
      .right(16, number)
      .right(36, value)
      .right(56, sd)
      .str();
}

inline std::string study(std::string_view tokens) {
  return CardText("*ST*").at(11, tokens).str();
}

/// The deck text: one card per line; line numbers are 1 + the index.
inline std::string deck_text(const std::vector<std::string>& cards) {
  std::string text;
  for (const auto& c : cards) text += c + "\n";
  return text;
}

}  // namespace inertc::test
