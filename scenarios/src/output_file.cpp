#include "output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "proprotor/scenarios/simulation.h"

namespace proprotor::scenarios {

void WriteTextFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (f) f << text;
    if (f) f.close();
    if (!f) {
      const std::string why = std::strerror(errno);
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + path + ": " + why);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + " (rename from " + tmp + "): " + ec.message());
}

std::string TimeHistoryCsv(const Eigen::MatrixXd& rows) {
  std::ostringstream c;
  const auto& cols = TimeHistoryColumns();
  for (size_t j = 0; j < cols.size(); ++j) c << (j ? "," : "") << cols[j];
  c << '\n' << std::setprecision(10);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    for (Eigen::Index j = 0; j < rows.cols(); ++j) c << (j ? "," : "") << rows(i, j);
    c << '\n';
  }
  return c.str();
}

}  // namespace proprotor::scenarios
