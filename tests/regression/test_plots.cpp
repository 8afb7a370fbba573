// inertc --plots on the shipped Arizona decks, as a user runs it: every figure of the thesis
// that applies is there as SVG, PNG, CSV and gnuplot script, listed in index.html; the SVG are
// XML with an <svg> root, the PNG are PNG; each CSV's numbers are those of the adjustment's
// --json file (and, for the study's schemes, of a separate adjustment of the deck under that
// scheme); the output is the same byte for byte on a second run; without gnuplot the run still
// succeeds, writes the data, and the listing says the plots were skipped. The README shows a
// figure that exists.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "inertc/report/gnuplot_process.hpp"
#include "inertc/report/plots.hpp"
#include "support/numeric_text.hpp"
#include "support/run_in_process.hpp"

using inertc::test::json_request;
using inertc::test::lines_of;
using inertc::test::read_file;
using inertc::test::run_in_process;
using inertc::test::run_process;
namespace fs = std::filesystem;

namespace {

using inertc::test::kExe;

bool have_gnuplot() {
  const char* path = std::getenv("PATH");
  return inertc::find_program("gnuplot", path ? path : "").has_value();
}

// The figures the thesis lists (§5.2, §5.4) under the names --plots gives them.
std::vector<std::string> parameter_stems() {
  return {"fig03-s1-s4-scale",      "fig04-s1-scale",
          "fig05-s1-scale-fwd-rev", "fig06-s4-scale",
          "fig07-s4-scale-fwd-rev", "fig08-s2-s5-s7-s8-misalignment",
          "fig09-s2-misalignment",  "fig10-s2-misalignment-fwd-rev",
          "fig11-s5-misalignment",  "fig12-s5-misalignment-fwd-rev",
          "fig13-s7-misalignment",  "fig14-s7-misalignment-fwd-rev",
          "fig15-s8-misalignment",  "fig16-s8-misalignment-fwd-rev",
          "fig17-s3-s6-s9-drift",   "fig18-s3-drift",
          "fig19-s3-drift-fwd-rev", "fig20-s6-drift",
          "fig21-s6-drift-fwd-rev", "fig22-s9-drift",
          "fig23-s9-drift-fwd-rev"};
}

std::vector<std::string> main_coordinate_stems() {
  return {"fig24-lat-diff-south-north", "fig27-lon-diff-west-east", "fig30-lat-diff-west-east",
          "fig33-lon-diff-south-north"};
}

std::vector<std::string> study_coordinate_stems() {
  std::vector<std::string> stems;
  for (const std::string& main : main_coordinate_stems()) {
    stems.push_back(main);
    stems.push_back(main.substr(0, 3) + std::to_string(std::stoi(main.substr(3, 2)) + 1) +
                    main.substr(5) + "-aaa-bbb-ccc");
    stems.push_back(main.substr(0, 3) + std::to_string(std::stoi(main.substr(3, 2)) + 2) +
                    main.substr(5) + "-ddd-eee-fff");
  }
  return stems;
}

using CsvRow = std::map<std::string, std::string>;

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields{""};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<CsvRow> read_csv(const fs::path& file) {
  const std::vector<std::string> lines = lines_of(read_file(file));
  REQUIRE(!lines.empty());
  const std::vector<std::string> header = csv_fields(lines[0]);
  std::vector<CsvRow> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::vector<std::string> fields = csv_fields(lines[i]);
    REQUIRE(fields.size() == header.size());
    CsvRow row;
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

double num(const CsvRow& row, const std::string& column) {
  return std::stod(row.at(column));
}

// Well-formed enough: an XML declaration, an <svg> root, and every element closed in order.
void check_svg(const fs::path& file) {
  const std::string text = read_file(file);
  INFO(file.string());
  REQUIRE(text.rfind("<?xml", 0) == 0);
  std::vector<std::string> open;
  std::string root;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at);
      REQUIRE(at != std::string::npos);
      continue;
    }
    if (text.compare(at, 9, "<![CDATA[") == 0) {
      at = text.find("]]>", at);
      REQUIRE(at != std::string::npos);
      continue;
    }
    const std::size_t end = text.find('>', at);
    REQUIRE(end != std::string::npos);
    const std::string tag = text.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      REQUIRE(!open.empty());
      REQUIRE(open.back() == tag.substr(1, tag.find_first_of(" \t\n", 1) - 1));
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (root.empty()) root = name;
    if (tag.back() != '/') open.push_back(name);
  }
  CHECK(root == "svg");
  CHECK(open.empty());
}

// The PNG signature, an IHDR chunk first, and the size the scripts ask for.
void check_png(const fs::path& file) {
  const std::string bytes = read_file(file);
  INFO(file.string());
  REQUIRE(bytes.size() > 5000);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(bytes.substr(12, 4) == "IHDR");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  CHECK(be32(16) == 1000);
  // The network figure is a map with its key below: taller than the graphs.
  CHECK(be32(20) == (file.stem() == "fig01-network" ? 1150 : 600));
}

struct PlotRun {
  fs::path dir;
  inertc::test::ProcessResult process;
  nlohmann::json json;
};

/// `inertc --plots DIR --json FILE` on the shipped deck `deck`: in process (run_deck, the
/// gnuplot looked for as main() looks for it), or, with `options` for the command line, the
/// executable itself.
PlotRun run_plots(const std::string& deck, const std::string& name,
                  const std::optional<std::string>& options = std::nullopt) {
  PlotRun run;
  run.dir = fs::temp_directory_path() / ("inertc-plots-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(run.dir);
  const fs::path json = run.dir.string() + ".json";
  const std::string deck_path = std::string(INERTC_DATA_DIR) + "/" + deck;
  if (options) {
    run.process =
        run_process("SOURCE_DATE_EPOCH=0 " + kExe + " --plots '" + run.dir.string() + "' --json '" +
                    json.string() + "' " + *options + " '" + deck_path + "'");
  } else {
    inertc::AdjustmentRequest request = json_request(json.string());
    request.plots =
        inertc::plots_from_environment(std::getenv("PATH"), std::getenv("INERTC_GNUPLOT"));
    request.plots.dir = run.dir.string();
    run.process = run_in_process(read_file(deck_path), request);
  }
  run.json = nlohmann::json::parse(read_file(json));
  fs::remove(json);
  return run;
}

const nlohmann::json& station(const nlohmann::json& adjustment, long ssn) {
  for (const auto& s : adjustment["stations"])
    if (s["ssn"] == ssn) return s;
  FAIL("station " << ssn << " not in the JSON");
  throw std::logic_error("unreachable");
}

// *80* latitude and longitude of every station, read from the deck's cards (columns 45-56
// DDMMSSsssss + N/S, 57-69 DDDMMSSsssss + E/W), in degrees, longitude positive east.
std::map<long, std::pair<double, double>> known_positions(const std::string& deck) {
  std::map<long, std::pair<double, double>> out;
  for (const std::string& line : lines_of(read_file(std::string(INERTC_DATA_DIR) + "/" + deck))) {
    if (line.size() < 69 || line.compare(6, 4, "*80*") != 0) continue;
    const auto angle = [&](std::size_t at, std::size_t degree_digits) {
      const double d = std::stod(line.substr(at, degree_digits));
      const double m = std::stod(line.substr(at + degree_digits, 2));
      const double s = std::stod(line.substr(at + degree_digits + 2, 7)) / 1e5;
      return d + m / 60.0 + s / 3600.0;
    };
    double lat = angle(44, 2);
    if (line[55] == 'S') lat = -lat;
    double lon = angle(56, 3);
    if (line[68] == 'W') lon = -lon;
    out[std::stol(line.substr(10, 4))] = {lat, lon};
  }
  return out;
}

// The coordinate-difference CSV of one figure against an adjustment's JSON stations and the
// deck's *80* cards: y is the shift north or east, x the change from station 1001 in arc-minutes.
void check_coordinate_csv(const fs::path& csv, const std::string& series,
                          const nlohmann::json& adjustment,
                          const std::map<long, std::pair<double, double>>& known) {
  INFO(csv.string() << " series " << series);
  const bool latitude_difference = csv.filename().string().find("-lat-") != std::string::npos;
  const bool south_north = csv.filename().string().find("south-north") != std::string::npos;
  int rows = 0;
  for (const CsvRow& row : read_csv(csv)) {
    if (row.at("series") != series) continue;
    ++rows;
    const long ssn = std::stol(row.at("ssn"));
    const nlohmann::json& s = station(adjustment, ssn);
    CHECK(num(row, "difference_m") == Approx(latitude_difference ? s["shift_north_m"].get<double>()
                                                                 : s["shift_east_m"].get<double>())
                                          .epsilon(0)
                                          .margin(1e-9));  // a nanometre
    const auto [lat, lon] = known.at(ssn);
    const auto [lat0, lon0] = known.at(1001);
    CHECK(num(row, "x") ==
          Approx(60.0 * (south_north ? lat - lat0 : lon - lon0)).epsilon(0).margin(1e-9));
    CHECK(num(row, "adjusted_latitude_deg") ==
          Approx(s["latitude_deg"].get<double>()).epsilon(0).margin(1e-12));
  }
  CHECK(rows == (south_north ? 12 : 13));  // 1001 and 2002-2012; 1001-1013
}

// Every run draws the network figure first (Figure 1), then the figures of `figures`.
void check_figure_files(const fs::path& dir, const std::vector<std::string>& figures) {
  std::vector<std::string> stems{"fig01-network"};
  stems.insert(stems.end(), figures.begin(), figures.end());
  const std::string index = read_file(dir / "index.html");
  const std::size_t first_figure = index.find("<figure>");
  REQUIRE(first_figure != std::string::npos);
  CHECK(index.find("fig01-network", first_figure) < index.find("</figure>", first_figure));
  for (const std::string& stem : stems) {
    INFO(stem);
    for (const char* ext : {".csv", ".gp"}) CHECK(fs::exists(dir / (stem + ext)));
    CHECK(index.find("\"" + stem + ".csv\"") != std::string::npos);
    if (!have_gnuplot()) continue;
    check_svg(dir / (stem + ".svg"));
    check_png(dir / (stem + ".png"));
    CHECK(index.find("<img src=\"" + stem + ".png\"") != std::string::npos);
  }
  CHECK(index.find("Figures 36-39") != std::string::npos);
  std::size_t csvs = 0;
  for (const auto& entry : fs::directory_iterator(dir)) csvs += entry.path().extension() == ".csv";
  CHECK(csvs == stems.size());
}

}  // namespace

TEST_CASE("inertc --plots draws the main adjustment's figures of data/arizona.dat", "[plots]") {
  if (!have_gnuplot())
    WARN(
        "gnuplot is not on PATH: the SVG and PNG checks are skipped (cmake/debian-packages.txt "
        "lists gnuplot-nox)");
  const PlotRun run = run_plots("arizona.dat", "main");
  REQUIRE(run.process.exit_code == 0);
  std::vector<std::string> stems = parameter_stems();
  for (const std::string& s : main_coordinate_stems()) stems.push_back(s);
  check_figure_files(run.dir, stems);
  if (have_gnuplot())
    CHECK(run.process.out.find("PLOTS: 26 FIGURES IN " + run.dir.string()) != std::string::npos);

  // One run serves every check below (plain blocks, not SECTIONs, which would run the whole
  // plots pipeline again for each).
  const nlohmann::json& adjustment = run.json["adjustments"][0];
  std::map<std::pair<int, int>, nlohmann::json> parameters;
  for (const auto& p : adjustment["parameters"])
    parameters[{p["category"].get<int>(), p["number"].get<int>()}] = p;

  {  // parameter figures: value, sd and value / sd as in the JSON, every leg once
    for (const std::string& stem : parameter_stems()) {
      INFO(stem);
      std::map<std::string, int> legs_per_series;
      for (const CsvRow& row : read_csv(run.dir / (stem + ".csv"))) {
        const int category = std::stoi(row.at("category").substr(1));
        const nlohmann::json& p = parameters.at({category, std::stoi(row.at("parameter"))});
        const double value = p["value"].get<double>();
        const double sd = p["sd"].get<double>();
        CHECK(num(row, "value") == value);
        CHECK(num(row, "sd") == sd);
        CHECK(num(row, "value_over_sd") == Approx(value / sd).epsilon(1e-14));
        const std::vector<int> legs = p["legs"].get<std::vector<int>>();
        CHECK(std::find(legs.begin(), legs.end(), std::stoi(row.at("leg"))) != legs.end());
        const bool forward = std::stoi(row.at("leg")) % 2 == 1;  // the deck's FORWARD legs
        CHECK(row.at("travel") == (forward ? "forward" : "reverse"));
        CHECK(num(row, "x") == num(row, "run") + (stem.ends_with("fwd-rev") || forward ? 0 : 0.5));
        ++legs_per_series[row.at("series")];
      }
      for (const auto& [series, legs] : legs_per_series)
        CHECK(legs == (stem.ends_with("fwd-rev") ? 18 : 36));
    }
  }
  {  // coordinate figures: the shifts of the JSON against the *80* cards
    const auto known = known_positions("arizona.dat");
    for (const std::string& stem : main_coordinate_stems())
      check_coordinate_csv(run.dir / (stem + ".csv"), "DCA", adjustment, known);
  }
  {  // the same files byte for byte on a second run
    const PlotRun again = run_plots("arizona.dat", "main-again");
    REQUIRE(again.process.exit_code == 0);
    for (const auto& entry : fs::directory_iterator(run.dir)) {
      INFO(entry.path().filename().string());
      if (entry.path().extension() == ".png") continue;  // cairo's bytes, not ours
      CHECK(read_file(entry.path()) == read_file(again.dir / entry.path().filename()));
    }
    fs::remove_all(again.dir);
  }
  fs::remove_all(run.dir);
}

TEST_CASE("inertc --plots with *ST*: Figures 24-35 compare the study's schemes AAA-FFF",
          "[plots]") {
  const PlotRun run = run_plots("arizona-study.dat", "study");
  REQUIRE(run.process.exit_code == 0);
  std::vector<std::string> stems = parameter_stems();
  for (const std::string& s : study_coordinate_stems()) stems.push_back(s);
  check_figure_files(run.dir, stems);
  // The AAA and FFF series against separate adjustments of the deck under those schemes.
  const std::string deck = read_file(std::string(INERTC_DATA_DIR) + "/arizona-study.dat");
  const auto known = known_positions("arizona-study.dat");
  for (const std::string scheme : {"AAA", "FFF"}) {
    std::string single;
    for (const std::string& line : lines_of(deck)) {
      if (line.size() >= 10 && line.compare(6, 4, "*ST*") == 0) continue;
      single += (line.size() >= 10 && line.compare(6, 4, "*AS*") == 0 ? line.substr(0, 10) + scheme
                                                                      : line) +
                "\n";
    }
    const fs::path json = run.dir.string() + "-" + scheme + ".json";
    const auto single_run = run_in_process(single, json_request(json.string()));
    REQUIRE(single_run.exit_code == 0);
    const nlohmann::json document = nlohmann::json::parse(read_file(json));
    fs::remove(json);
    const nlohmann::json& adjustment = document["adjustments"][0];
    REQUIRE(adjustment["scheme"] == scheme);
    const std::string lower = scheme == "AAA" ? "aaa" : "fff";
    for (const std::string& stem : study_coordinate_stems()) {
      const bool auxiliary = stem.ends_with("-ccc") || stem.ends_with("-fff");
      if (!auxiliary || stem.find(lower) != std::string::npos)
        check_coordinate_csv(run.dir / (stem + ".csv"), scheme, adjustment, known);
    }
  }
  fs::remove_all(run.dir);
}

TEST_CASE("Without gnuplot the adjustment runs, the data are written, the listing says why",
          "[plots]") {
  // The executable itself, end to end: --plots, --gnuplot and --json on its command line.
  const PlotRun run = run_plots("arizona.dat", "nognuplot", "--gnuplot /nonexistent/gnuplot");
  REQUIRE(run.process.exit_code == 0);
  CHECK(run.process.out.find("PLOTS SKIPPED: gnuplot not found (no program "
                             "\"/nonexistent/gnuplot\")") != std::string::npos);
  CHECK(run.process.out.find("END OF INERTC") != std::string::npos);
  CHECK(run.process.err.find("plots skipped") != std::string::npos);
  for (const std::string& stem : parameter_stems()) {
    CHECK(fs::exists(run.dir / (stem + ".csv")));
    CHECK(!fs::exists(run.dir / (stem + ".png")));
  }
  const std::string index = read_file(run.dir / "index.html");
  CHECK(index.find("The figures were not drawn: gnuplot not found") != std::string::npos);
  CHECK(index.find("<img") == std::string::npos);
  fs::remove_all(run.dir);
}

TEST_CASE("A --plots directory that cannot be made fails at once, before the adjustment",
          "[plots]") {
  const fs::path file =
      fs::temp_directory_path() / ("inertc-plots-" + std::to_string(::getpid()) + "-file");
  { std::ofstream(file) << "a file, not a directory\n"; }
  const auto run = run_process(kExe + " --plots '" + (file / "sub").string() + "' '" +
                               INERTC_DATA_DIR + "/arizona.dat'");
  CHECK(run.exit_code == 64);
  CHECK(run.out.empty());  // found before anything is read: no adjustment, no listing
  CHECK(run.err == "inertc: cannot write the --plots directory \"" + (file / "sub").string() +
                       "\": Not a directory\n");
  fs::remove(file);
}

TEST_CASE("The README shows a figure that is a PNG in data/figures", "[plots]") {
  const std::string readme = read_file(std::string(INERTC_SOURCE_DIR) + "/README.md");
  const std::string marker = "](data/figures/";
  const std::size_t at = readme.find(marker);
  REQUIRE(at != std::string::npos);
  const std::size_t end = readme.find(')', at);
  const std::string path = readme.substr(at + 2, end - at - 2);
  CHECK(path.ends_with(".png"));
  const std::string bytes = read_file(std::string(INERTC_SOURCE_DIR) + "/" + path);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(bytes.size() > 5000);
}
