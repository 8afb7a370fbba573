#pragma once
/// \file map_datum.hpp
/// The deck's datum as the map exports need it, through PROJ (Debian's libproj, 9.1): the
/// `*13*` datum named by its EPSG geographic CRS, the adjusted positions carried to WGS 84 for
/// GeoJSON (RFC 7946 means WGS 84) and KML, with the operation PROJ chose and the accuracy EPSG
/// states for it, and the projected coordinates of `--crs EPSG:NNNN` (UTM, State Plane) with
/// their grid convergence and scale factor (PROJ's proj_factors).
///
/// Which operation PROJ uses depends on what is installed: Debian's offline proj-data has no
/// NADCON grid, so NAD 27 -> WGS 84 over the conterminous United States is EPSG's 10 m Helmert
/// shift (EPSG:1173); with the grid installed PROJ takes the grid and says so. Units: radians
/// (longitude positive east) and metres at this interface.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "inertc/deck/ellipsoid.hpp"

namespace inertc {

/// A datum that cannot be named by EPSG, or a CRS PROJ does not know: the map outputs cannot
/// say where the positions are, and are not written.
class MapDatumError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The EPSG code of the geographic CRS of a `*13*` datum name: NAD 27 4267, NAD 83 4269,
/// WGS 84 4326, in the spellings NGS and users write ("NORTH AMERICAN DATUM-27 CLARKE 1866",
/// "NAD 83", "WGS84", "WORLD GEODETIC SYSTEM 1984"); none for any other name.
[[nodiscard]] std::optional<int> epsg_of_datum(std::string_view name);

/// The EPSG code of a deck's datum, checked against its ellipsoid (NAD 27 is Clarke 1866,
/// NAD 83 GRS 80, WGS 84 its own, to 1 mm in a and 1e-6 in 1/f). `named` false is a deck
/// without `*13*`. Throws MapDatumError saying what was found and what is expected.
[[nodiscard]] int map_datum_epsg(const Ellipsoid& ellipsoid, bool named);

/// The PROJ release linked, "9.1.1".
[[nodiscard]] std::string proj_release();

/// A position on a geographic CRS: radians.
struct GeographicPosition {
  double latitude = 0.0;
  double longitude = 0.0;
};

/// Positions carried to WGS 84 (EPSG:4326), and how.
struct Wgs84Positions {
  int source_epsg = 0;
  std::vector<GeographicPosition> positions;  ///< in the order given
  /// The operations PROJ used, by name ("NAD27 to WGS 84 (4)"), each once in order of use.
  std::vector<std::string> operations;
  /// The accuracy EPSG states for them, metres (the largest when several); none when an
  /// operation states none (a "ballpark" shift that only swaps the ellipsoid, for one).
  std::optional<double> accuracy_m;
  bool identity = false;  ///< the datum is WGS 84 itself
};

/// `positions` (on EPSG:`source_epsg`) carried to WGS 84 by PROJ, the operation chosen for each
/// point by its area of use, as `cs2cs EPSG:source EPSG:4326` chooses it.
[[nodiscard]] Wgs84Positions to_wgs84(int source_epsg,
                                      const std::vector<GeographicPosition>& positions);

/// A position on a projected CRS, with the projection's local distortion there.
struct ProjectedPosition {
  double easting = 0.0;          ///< in the CRS's unit (metres, or US survey feet for some zones)
  double northing = 0.0;         ///< likewise
  double convergence_deg = 0.0;  ///< meridian convergence: grid north from true north, degrees
  double scale_factor = 1.0;     ///< point scale factor (k; the meridional and parallel scale
                                 ///< agree for a conformal projection)
};

/// A projected CRS (`--crs EPSG:NNNN`) and the positions in it.
struct ProjectedCoordinates {
  std::string crs;        ///< as asked, "EPSG:26912"
  std::string name;       ///< PROJ's name of it, "NAD27 / UTM zone 12N"
  std::string unit;       ///< its axis unit, "metre", "US survey foot"
  std::string operation;  ///< what PROJ used from the deck's datum to it
  std::vector<ProjectedPosition> positions;
};

/// `positions` (on EPSG:`source_epsg`) in the projected CRS `crs` ("EPSG:NNNN"), with grid
/// convergence and scale factor from proj_factors. Throws MapDatumError for a CRS that PROJ does
/// not know or that is not projected.
[[nodiscard]] ProjectedCoordinates project(int source_epsg, const std::string& crs,
                                           const std::vector<GeographicPosition>& positions);

}  // namespace inertc
