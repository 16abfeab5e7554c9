// WGS84 geodetic <-> ECEF conversion, through GeographicLib::Geocentric
// (Karney, "Geodesics on an ellipsoid of revolution"; the reverse is exact
// to round-off at every height). Shared by the filter and the GPS decoders,
// so that a receiver's ECEF fix and the filter's position convert alike.
#pragma once

#include <Eigen/Dense>

#include "core/geodetic.h"

namespace navd::earth {

/// ECEF position (m) of a geodetic point.
Eigen::Vector3d geodetic_to_ecef(const Geodetic& g);

/// Geodetic coordinates of an ECEF position (m).
Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_e_m);

}  // namespace navd::earth
