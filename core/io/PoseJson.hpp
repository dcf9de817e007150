// A part's pose in JSON, as product.json and an import manifest write it:
// {"translation": [x, y, z]} with "rotation" (3 rows of 3 numbers,
// orthonormal, determinant +1) or "quaternion" ([x, y, z, w], unit); each
// optional. Errors name the field (JsonReader::fail).
#pragma once

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include "core/support/JsonReader.hpp"

namespace asmplan {

Eigen::Isometry3d parsePose(const JsonReader& r);

// The pose as parsePose reads it: {"translation": [...], "rotation": [3 rows]},
// each number rounded to 1e-9 (no -0, no 1e-17 for zero).
nlohmann::ordered_json poseJson(const Eigen::Isometry3d& pose);
// A vector as [x, y, z], rounded the same way (GraphJson.hpp has vectorJson, its text for streamed output).
nlohmann::ordered_json roundedVector(const Eigen::Vector3d& v);

}  // namespace asmplan
