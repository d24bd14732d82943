#pragma once
/// @file
/// The `proprotor` command line, as a library function so tests can run it.
///   proprotor info  <vehicle.yaml> [--nacelle-deg A] [--out DIR]
///   proprotor modes <vehicle.yaml> --rpm LIST [--out DIR]
///   proprotor rotor <vehicle.yaml> --rotor right|left --rpm R --collective-deg C ... (rotor_driver.h)
///   proprotor bench shooting [--starts N] [--threads T] [--out DIR]          (bench_shooting.h)
///   proprotor trim <vehicle.yaml> --speed-kt LIST ...                        (trim_command.h)
///   proprotor simulate <scenario.yaml> [--out DIR] [--plots 0|1]             (simulation.h)
///   proprotor optimize <maneuver.yaml> [--method M] [--speed-kt V] ...       (maneuver.h)
///   proprotor hv <hv.yaml> [--out DIR] [--plots 0|1]                         (hv.h)
/// Bad arguments print a message naming the argument and what was expected and return 2; a
/// failed run returns 1.

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace proprotor::scenarios {

/// Parsed `--key value` options and positional arguments of one subcommand.
struct CliArguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  ///< key without the leading "--"
};

/// Splits args into positionals and --key value pairs (also --key=value).
/// @param allowed option keys this subcommand accepts.
/// @throws std::invalid_argument for an unknown option or a missing value.
CliArguments ParseCliArguments(const std::vector<std::string>& args, const std::vector<std::string>& allowed,
                               const std::string& command);

/// One finite number, e.g. "589" or "-3.5". @throws std::invalid_argument naming `what`.
double ParseNumber(const std::string& text, const std::string& what);

/// An on/off option (`--plots 0`, `--verbose 1`): 0 or 1, `fallback` when absent.
/// @throws std::invalid_argument naming the option and its value otherwise.
bool FlagOption(const CliArguments& a, const std::string& name, bool fallback);

/// Comma-separated numbers, e.g. "0,300,589". @throws std::invalid_argument naming `what`.
std::vector<double> ParseNumberList(const std::string& text, const std::string& what);

/// Runs one command line; returns the process exit status.
int RunCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace proprotor::scenarios
