#pragma once
/// @file
/// Result files written whole or not at all (internal to scenarios).
#include <Eigen/Core>

#include <string>

namespace proprotor::scenarios {

/// Writes `text` to `path` through `path`.tmp and a rename, so a reader (a rerun of a sweep, a
/// `--guess`) never sees a file cut by a full disk or a kill.
/// @throws std::runtime_error naming the file and the system's reason.
void WriteTextFile(const std::string& path, const std::string& text);

/// A time history as CSV text: the header TimeHistoryColumns(), then one line per row of `rows`
/// (10 significant digits).
std::string TimeHistoryCsv(const Eigen::MatrixXd& rows);

}  // namespace proprotor::scenarios
