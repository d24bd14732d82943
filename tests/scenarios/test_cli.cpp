// The proprotor command line: output contracts (JSON keys, CSV columns) and argument errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "proprotor/scenarios/cli.h"

namespace proprotor::scenarios {
namespace {

const std::string kVehicle = std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/vehicles/xv15.yaml";

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("proprotor_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(Cli, ModesWritesTheDocumentedJsonAndCsv) {
  const std::string dir = TempDir("modes");
  std::ostringstream out, err;
  ASSERT_EQ(RunCli({"modes", kVehicle, "--rpm", "0,589", "--out", dir}, out, err), 0) << err.str();
  std::ifstream js(dir + "/modes.json");
  ASSERT_TRUE(js.good());
  const nlohmann::json doc = nlohmann::json::parse(js);
  ASSERT_EQ(doc["rotor_speeds"].size(), 2u);
  const auto& hover = doc["rotor_speeds"][1];
  EXPECT_DOUBLE_EQ(hover["rpm"].get<double>(), 589.0);
  ASSERT_GE(hover["modes"].size(), 2u);
  bool flap = false, lag = false;
  for (const auto& m : hover["modes"]) {
    ASSERT_TRUE(m.contains("type") && m.contains("frequency_hz") && m.contains("per_rev"));
    const double per_rev = m["per_rev"].get<double>();
    // per_rev is the frequency over the rotor speed (589 rpm = 9.8167 Hz).
    EXPECT_NEAR(per_rev, m["frequency_hz"].get<double>() / (589.0 / 60.0), 1e-9);
    flap |= m["type"] == "flap";
    lag |= m["type"] == "lag";
  }
  EXPECT_TRUE(flap && lag);
  EXPECT_TRUE(doc["rotor_speeds"][0]["modes"][0]["per_rev"].is_null());  // undefined at 0 rpm
  std::ifstream csv(dir + "/modes.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "rpm,rotor_speed_radps,label,type,frequency_hz,per_rev,damping_ratio");
}

TEST(Cli, InfoReportsThePartitionAndWritesSummary) {
  const std::string dir = TempDir("info");
  std::ostringstream out, err;
  ASSERT_EQ(RunCli({"info", kVehicle, "--out", dir}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("right.shaft.speed"), std::string::npos);
  std::ifstream js(dir + "/vehicle_summary.json");
  const nlohmann::json doc = nlohmann::json::parse(js);
  EXPECT_NEAR(doc["mass_kg"].get<double>(), 5897.0, 1.0);  // TMX 3.1.1: 13,000 lb
  EXPECT_EQ(doc["num_states"].get<int>(), static_cast<int>(doc["states"].size()));
}

TEST(Cli, BadArgumentsNameTheProblemAndReturnTwo) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCli({"modes", kVehicle, "--rpm", "0,fast"}, out, err), 2);
  EXPECT_NE(err.str().find("'fast'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCli({"modes", kVehicle, "--rpm", "-5"}, out, err), 2);
  EXPECT_NE(err.str().find(">= 0 rpm"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCli({"modes", kVehicle, "--speed", "3"}, out, err), 2);
  EXPECT_NE(err.str().find("unknown option --speed"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCli({"modes", kVehicle}, out, err), 2);
  EXPECT_NE(err.str().find("--rpm LIST is required"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCli({"fly"}, out, err), 2);
  EXPECT_NE(err.str().find("unknown command 'fly'"), std::string::npos);
  err.str("");
  EXPECT_EQ(RunCli({"info", "/nonexistent/vehicle.yaml"}, out, err), 2);
  EXPECT_NE(err.str().find("/nonexistent/vehicle.yaml"), std::string::npos) << err.str();
  // On/off options take 0 or 1, checked before any work (`--plots no` once still plotted).
  err.str("");
  EXPECT_EQ(RunCli({"optimize", std::string(PROPROTOR_SOURCE_DIR) + "/scenarios/maneuvers/rto_lower.yaml", "--plots", "no"}, out, err), 2);
  EXPECT_NE(err.str().find("--plots: expected 0 or 1, got 'no'"), std::string::npos) << err.str();
  err.str("");
  EXPECT_EQ(RunCli({"trim", kVehicle, "--speed-kt", "0", "--verbose", "yes"}, out, err), 2);
  EXPECT_NE(err.str().find("--verbose: expected 0 or 1, got 'yes'"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace proprotor::scenarios
