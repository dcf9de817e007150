// A part's pose in JSON, as product.json and an import manifest write it:
// {"translation": [x, y, z]} with "rotation" (3 rows of 3 numbers,
// orthonormal, determinant +1) or "quaternion" ([x, y, z, w], unit); each
// optional. Errors name the field (JsonReader::fail).
#pragma once

#include <Eigen/Geometry>

#include "core/JsonReader.hpp"

namespace asmplan {

Eigen::Isometry3d parsePose(const JsonReader& r);

}  // namespace asmplan
