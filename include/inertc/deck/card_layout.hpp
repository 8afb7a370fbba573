#pragma once
/// \file card_layout.hpp
/// The 80-column contract of the deck (data/DECK-FORMAT.md) written down once: every record
/// code, what it holds, and the columns of each of its fields. The reader takes its fields from
/// here, the writer places its text by them, and the listing's table of records read lists
/// them, so a change of layout (a wider station number, say) is one change in this file.
///
/// Columns are 1-based and inclusive, as in the contract. Numeric fields hold at most
/// largest_number(field): as many decimal digits as the field has columns.

#include <array>
#include <span>
#include <string_view>

#include "inertc/deck/observation_model.hpp"

namespace inertc {

/// How the writer places text that is shorter than its field.
enum class Align { Left, Right };

/// A field of a card: columns first..last, its name in messages, its alignment on output.
struct Field {
  int first = 0;
  int last = 0;
  std::string_view name;
  Align align = Align::Left;

  [[nodiscard]] constexpr int width() const { return last - first + 1; }
};

/// The largest number a field of decimal digits holds: 9, 99, 999, ...
[[nodiscard]] constexpr long long largest_number(const Field& f) {
  long long n = 1;
  for (int k = 0; k < f.width(); ++k) n *= 10;
  return n - 1;
}

namespace layout {

inline constexpr int kWidth = 80;

/// The columns of a card from column `first` to the end of the card.
[[nodiscard]] constexpr Field rest_of_card(int first, std::string_view name) {
  return {first, kWidth, name};
}

inline constexpr Field kSequence{1, 6, "sequence number", Align::Right};
inline constexpr Field kCode{7, 10, "record code"};

/// `*AA*`
namespace title {
inline constexpr Field kTitle{11, 80, "title"};
inline constexpr std::array kFields{kTitle};
}  // namespace title

/// `*13*`
namespace datum {
inline constexpr Field kName{11, 50, "datum name"};
inline constexpr Field kSemiMajorAxis{51, 60, "semi-major axis", Align::Right};  ///< millimetres
inline constexpr Field kInverseFlattening{61, 70, "inverse flattening", Align::Right};  ///< 1e-7
inline constexpr Field kUnused{71, 80, "unused"};
inline constexpr std::array kFields{kName, kSemiMajorAxis, kInverseFlattening, kUnused};
}  // namespace datum

/// `*OP*`: blank-separated KEY=VALUE words.
namespace options {
inline constexpr Field kOptions{11, 80, "option"};
inline constexpr std::array kFields{kOptions};
}  // namespace options

/// `*80*`. The elevation field 70-76 is read in three layouts (data/DECK-FORMAT.md): inertc's,
/// with an explicit decimal point in 70-76; NGS's 1987 layout (TOLADD documentation, Appendix A),
/// `EEEEee` in 70-75 with the point implied between 73 and 74 and an elevation code in 76; and
/// NGS's current Blue Book layout, 70-76 blank and the height on the `*86*` record that follows.
struct station {
  static constexpr Field kSsn{11, 14, "SSN", Align::Right};
  static constexpr Field kName{15, 44, "station name"};
  static constexpr Field kLatitude{45, 55, "latitude"};
  static constexpr Field kLatitudeHemisphere{56, 56, "latitude hemisphere"};
  static constexpr Field kLongitude{57, 68, "longitude"};
  static constexpr Field kLongitudeHemisphere{69, 69, "longitude hemisphere"};
  static constexpr Field kElevation{70, 76, "elevation", Align::Right};
  static constexpr Field kStateCode{77, 78, "state code"};
  /// NGS's station order and type (Blue Book Annex E), kept for the writer.
  static constexpr Field kOrderType{79, 80, "order and type"};
  /// The 1987 layout's parts of the elevation field.
  static constexpr Field kElevation1987{70, 75, "elevation (EEEEee)", Align::Right};
  static constexpr Field kElevationCode1987{76, 76, "elevation code"};
  static constexpr std::array kFields{
      kSsn,       kName,      kLatitude, kLatitudeHemisphere, kLongitude, kLongitudeHemisphere,
      kElevation, kStateCode, kOrderType};
};

/// `*86*`: NGS's orthometric, geoid and ellipsoid height record (Blue Book Volume I, the current
/// layout; checked against NGS ADJUST's sample B-file). inertc reads the orthometric height and
/// keeps the rest of the card unread; the record belongs to the `*80*` just before it.
struct height {
  static constexpr Field kSsn{11, 14, "SSN", Align::Right};
  static constexpr Field kBlank{15, 16, "unused"};
  /// `MMMMmmm`, 3 implied decimals, a '-' just left of the first digit when negative.
  static constexpr Field kOrthometricHeight{17, 23, "orthometric height", Align::Right};
  static constexpr Field kOrthometricCode{24, 24, "orthometric height code"};
  /// Order and class, NGSIDB indicator, datum, organization, geoid and ellipsoid heights with
  /// their codes, comments (columns 25-80): NGS's, not inertc's.
  static constexpr Field kRest{25, 80, "NGS height fields"};
  static constexpr std::array kFields{kSsn, kBlank, kOrthometricHeight, kOrthometricCode, kRest};
};

/// `*FX*`: standard errors in metres, blank for the default.
struct held {
  static constexpr Field kSsn = station::kSsn;
  static constexpr Field kLatitudeSd{15, 24, "latitude standard error", Align::Right};
  static constexpr Field kLongitudeSd{25, 34, "longitude standard error", Align::Right};
  static constexpr Field kElevationSd{35, 44, "elevation standard error", Align::Right};
  static constexpr Field kUnused{45, 80, "unused"};
  static constexpr std::array kFields{kSsn, kLatitudeSd, kLongitudeSd, kElevationSd, kUnused};
};

/// `*AS*`: a three-letter group code or a nine-letter code, from column 11.
namespace scheme {
inline constexpr Field kGroupCode{11, 13, "group code"};
inline constexpr Field kNineLetterCode{11, 19, "scheme code"};
inline constexpr Field kAnyCode{11, 80, "scheme code"};
inline constexpr std::array kFields{kNineLetterCode};
}  // namespace scheme

/// `*AL*`: one field per category S1..S9, 5 columns each.
namespace control {
inline constexpr int kFirst = 11;
inline constexpr int kFieldWidth = 5;
/// The field of category 0..8.
[[nodiscard]] constexpr Field category(int c) {
  return {kFirst + kFieldWidth * c, kFirst + kFieldWidth * c + kFieldWidth - 1,
          system_parameter_name(c), Align::Right};
}
inline constexpr Field kUnused{kFirst + kFieldWidth * kCategories, 80, "unused"};
inline constexpr std::array kFields{category(0), category(1), category(2), category(3), category(4),
                                    category(5), category(6), category(7), category(8), kUnused};
}  // namespace control

/// `*PW*`
namespace weight {
inline constexpr Field kCategory{11, 11, "category"};
inline constexpr Field kNumber{12, 16, "parameter number", Align::Right};  ///< blank: all
inline constexpr Field kValue{17, 36, "a-priori value", Align::Right};
inline constexpr Field kSd{37, 56, "standard error", Align::Right};
inline constexpr Field kUnused{57, 80, "unused"};
inline constexpr std::array kFields{kCategory, kNumber, kValue, kSd, kUnused};
}  // namespace weight

/// `*ST*`: blank-separated scheme codes, ALL96, ALL216.
namespace study {
inline constexpr Field kSchemes{11, 80, "study"};
inline constexpr std::array kFields{kSchemes};
}  // namespace study

/// `*LG*`
struct leg {
  static constexpr Field kNumber{11, 14, "leg number", Align::Right};
  static constexpr Field kRun{15, 18, "run number", Align::Right};
  static constexpr Field kDate{19, 26, "date"};
  static constexpr Field kDirection{27, 27, "direction"};
  static constexpr Field kRemark{28, 80, "remark"};
  static constexpr std::array kFields{kNumber, kRun, kDate, kDirection, kRemark};
};

/// `*UP*` and `*MK*`: the position the system showed.
struct reading {
  static constexpr Field kSsn = station::kSsn;
  static constexpr Field kTime{15, 22, "time"};
  static constexpr Field kUnused{23, 23, "unused"};
  static constexpr Field kLatitude{24, 34, "latitude"};
  static constexpr Field kLatitudeHemisphere{35, 35, "latitude hemisphere"};
  static constexpr Field kLongitude{36, 47, "longitude"};
  static constexpr Field kLongitudeHemisphere{48, 48, "longitude hemisphere"};
  static constexpr Field kElevation{49, 57, "elevation", Align::Right};
  static constexpr Field kRemark{58, 80, "remark"};
  static constexpr std::array kFields{
      kSsn,       kTime,  kUnused, kLatitude, kLatitudeHemisphere, kLongitude, kLongitudeHemisphere,
      kElevation, kRemark};
};

/// The wide numbering (`*OP*NUMBERS=WIDE`): station numbers of up to 7 digits and leg and run
/// numbers of up to 6, for networks beyond 9,999 stations or legs. Only the cards that hold
/// those numbers change: the number takes the columns it needs and the fields after it move
/// right by as many (the `*80*` name, which shrinks, excepted).
struct station_wide {
  static constexpr Field kSsn{11, 17, "SSN", Align::Right};
  static constexpr Field kName{18, 44, "station name"};
  static constexpr Field kLatitude = station::kLatitude;
  static constexpr Field kLatitudeHemisphere = station::kLatitudeHemisphere;
  static constexpr Field kLongitude = station::kLongitude;
  static constexpr Field kLongitudeHemisphere = station::kLongitudeHemisphere;
  static constexpr Field kElevation = station::kElevation;
  static constexpr Field kStateCode = station::kStateCode;
  static constexpr Field kOrderType = station::kOrderType;
  static constexpr Field kElevation1987 = station::kElevation1987;
  static constexpr Field kElevationCode1987 = station::kElevationCode1987;
  static constexpr std::array kFields{
      kSsn,       kName,      kLatitude, kLatitudeHemisphere, kLongitude, kLongitudeHemisphere,
      kElevation, kStateCode, kOrderType};
};

/// `*FX*` with the wide numbering.
struct held_wide {
  static constexpr Field kSsn = station_wide::kSsn;
  static constexpr Field kLatitudeSd{18, 27, "latitude standard error", Align::Right};
  static constexpr Field kLongitudeSd{28, 37, "longitude standard error", Align::Right};
  static constexpr Field kElevationSd{38, 47, "elevation standard error", Align::Right};
  static constexpr Field kUnused{48, 80, "unused"};
  static constexpr std::array kFields{kSsn, kLatitudeSd, kLongitudeSd, kElevationSd, kUnused};
};

/// `*LG*` with the wide numbering.
struct leg_wide {
  static constexpr Field kNumber{11, 16, "leg number", Align::Right};
  static constexpr Field kRun{17, 22, "run number", Align::Right};
  static constexpr Field kDate{23, 30, "date"};
  static constexpr Field kDirection{31, 31, "direction"};
  static constexpr Field kRemark{32, 80, "remark"};
  static constexpr std::array kFields{kNumber, kRun, kDate, kDirection, kRemark};
};

/// `*UP*` and `*MK*` with the wide numbering.
struct reading_wide {
  static constexpr Field kSsn = station_wide::kSsn;
  static constexpr Field kTime{18, 25, "time"};
  static constexpr Field kUnused{26, 26, "unused"};
  static constexpr Field kLatitude{27, 37, "latitude"};
  static constexpr Field kLatitudeHemisphere{38, 38, "latitude hemisphere"};
  static constexpr Field kLongitude{39, 50, "longitude"};
  static constexpr Field kLongitudeHemisphere{51, 51, "longitude hemisphere"};
  static constexpr Field kElevation{52, 60, "elevation", Align::Right};
  static constexpr Field kRemark{61, 80, "remark"};
  static constexpr std::array kFields{
      kSsn,       kTime,  kUnused, kLatitude, kLatitudeHemisphere, kLongitude, kLongitudeHemisphere,
      kElevation, kRemark};
};

}  // namespace layout

/// One record type of the contract.
struct RecordLayout {
  std::string_view code;          ///< columns 7-10, e.g. `*80*`
  std::string_view holds;         ///< what its cards hold, as the listing says it
  std::span<const Field> fields;  ///< in column order, columns 11-80
  /// False for a record the listing's table of records read names only when the deck has one
  /// (NGS's `*86*`, which inertc decks need not carry).
  bool always_listed = true;
};

/// The record codes of the contract in deck order.
inline constexpr std::array<RecordLayout, 13> kRecordLayouts{{
    {"*AA*", "TITLE", layout::title::kFields},
    {"*13*", "DATUM AND ELLIPSOID", layout::datum::kFields},
    {"*OP*", "OPTIONS", layout::options::kFields},
    {"*80*", "STATIONS", layout::station::kFields},
    {"*86*", "NGS HEIGHTS", layout::height::kFields, false},
    {"*FX*", "HELD STATIONS", layout::held::kFields},
    {"*AS*", "ALLOCATION SCHEME", layout::scheme::kFields},
    {"*AL*", "ALLOCATION CONTROL", layout::control::kFields},
    {"*PW*", "PARAMETER WEIGHTS", layout::weight::kFields},
    {"*ST*", "ALLOCATION STUDY", layout::study::kFields},
    {"*LG*", "LEGS", layout::leg::kFields},
    {"*UP*", "UPDATE READINGS", layout::reading::kFields},
    {"*MK*", "MARK READINGS", layout::reading::kFields},
}};

/// The same with the wide numbering (`*OP*NUMBERS=WIDE`).
inline constexpr std::array<RecordLayout, 13> kWideRecordLayouts{{
    kRecordLayouts[0],
    kRecordLayouts[1],
    kRecordLayouts[2],
    {"*80*", "STATIONS", layout::station_wide::kFields},
    kRecordLayouts[4],
    {"*FX*", "HELD STATIONS", layout::held_wide::kFields},
    kRecordLayouts[6],
    kRecordLayouts[7],
    kRecordLayouts[8],
    kRecordLayouts[9],
    {"*LG*", "LEGS", layout::leg_wide::kFields},
    {"*UP*", "UPDATE READINGS", layout::reading_wide::kFields},
    {"*MK*", "MARK READINGS", layout::reading_wide::kFields},
}};

/// The record layouts of a numbering.
[[nodiscard]] constexpr const std::array<RecordLayout, 13>& record_layouts(bool wide) {
  return wide ? kWideRecordLayouts : kRecordLayouts;
}

/// The fields whose columns depend on the numbering, for the messages that cite them.
struct NumberedFields {
  Field station_ssn;
  Field held_ssn;
  Field leg_number;
  Field leg_direction;
  Field reading_ssn;
  Field reading_time;
  Field reading_latitude;
  Field reading_elevation;
};

/// Those fields under the standard (`wide` false) or the wide numbering.
[[nodiscard]] constexpr NumberedFields numbered_fields(bool wide) {
  if (wide)
    return {layout::station_wide::kSsn,      layout::held_wide::kSsn,
            layout::leg_wide::kNumber,       layout::leg_wide::kDirection,
            layout::reading_wide::kSsn,      layout::reading_wide::kTime,
            layout::reading_wide::kLatitude, layout::reading_wide::kElevation};
  return {layout::station::kSsn,      layout::held::kSsn,         layout::leg::kNumber,
          layout::leg::kDirection,    layout::reading::kSsn,      layout::reading::kTime,
          layout::reading::kLatitude, layout::reading::kElevation};
}

/// The layout of a record code, or nullptr for a code outside the contract.
[[nodiscard]] constexpr const RecordLayout* record_layout(std::string_view code,
                                                          bool wide = false) {
  for (const RecordLayout& r : record_layouts(wide))
    if (r.code == code) return &r;
  return nullptr;
}

}  // namespace inertc
