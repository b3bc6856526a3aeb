#pragma once
/// @file path_csv.hpp
/// Writing the path CSV of cli-and-formats.md (x,y,yaw), the file io::readRecordedPath reads.

#include <filesystem>
#include <ostream>
#include <vector>

#include "fourws/pose.hpp"

namespace fourws::io {

/// Writes "x,y,yaw" and one row per pose: x and y with 12 significant digits, yaw with
/// max_digits10 (it reads back as the same double, so a yaw in (-pi, pi] stays in it).
void writePathCsv(std::ostream& out, const std::vector<Pose2>& path);

/// The same into `file` (created or replaced).
/// @throws std::invalid_argument "cannot write 'FILE'" when it cannot be opened.
void writePathCsv(const std::filesystem::path& file, const std::vector<Pose2>& path);

}  // namespace fourws::io
