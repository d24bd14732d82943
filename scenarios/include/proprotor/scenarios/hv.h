#pragma once
/// @file
/// The Height-Velocity diagram sweep (paper section 5, figures 3-4): for each initial forward
/// speed, the lower branch (RTO lower: the highest H(0) from which a landing is safe) and the
/// upper branch (the higher of RTO upper and CTO, as the paper draws it), in helicopter mode and
/// with nacelle tilt (DNAC) as a control.
///
/// Each maneuver file is a chain: its speeds are solved in order, each warm-started from the
/// previous speed's solution. Chains run in parallel (`parallel_chains`), each solve with the
/// remaining cores for its finite differences. Every finished point is appended to hv.csv at
/// once (and its own directory written); a rerun skips the points hv.csv already has as
/// converged, so an interrupted sweep resumes. The upper-branch points of a mode are searched
/// above its lower point at the same speed (every height up to it lands). A chain stops at the
/// first speed where its mode's lower branch is at or above the upper branch (the branches have
/// met) or above one where the lower branch ended on its file's H0_max bound. The lower chain
/// sees only the upper rows already recorded when it gets to a speed (it does not wait for the
/// upper points, which wait for it), so a fresh sweep may solve lower points past the speed where
/// the branches meet; a DNAC chain waits for the helicopter lower point at each speed. A row of
/// hv.csv of another maneuver than the file names for its branch is solved again.
///
/// LoadHvSweep checks the files' places: the lower branch maximizes H(0), the upper-branch
/// candidates minimize it, the `dnac` files have the nacelle control and the `helicopter` ones
/// not, and no two places share a maneuver name (the point directories are named by it).
#include <iosfwd>
#include <string>
#include <vector>

namespace proprotor::scenarios {

/// One mode of the diagram: its maneuver files (resolved paths; empty = not swept).
struct HvMode {
  std::string name;       ///< "helicopter" or "dnac"
  std::string rto_lower;  ///< lower branch
  std::string rto_upper;  ///< upper-branch candidate: rejected take-off
  std::string cto;        ///< upper-branch candidate: continued take-off
};

struct HvSweep {
  std::string name;
  std::string source_file;
  std::vector<double> speeds_kt;         ///< ascending, >= 0
  std::vector<HvMode> modes;
  int parallel_chains = 1;               ///< chains solved at once (>= 1)
};

/// @throws InputError naming file, key, value and what was expected; unknown keys are errors.
HvSweep LoadHvSweep(const std::string& path);

/// `proprotor hv <hv.yaml> [--out DIR] [--plots 0]`: writes DIR/hv.csv (columns speed_kt, branch,
/// dnac, status, H0_m, maneuver, Tf_s, iterations, wall_s, on_bound; branch "lower", "upper_rto",
/// "upper_cto" and "upper" = the higher of the two; on_bound the BoxBoundsReached of the point,
/// ";"-separated, empty if none), DIR/points/<maneuver>_<speed>kt/ and
/// DIR/hv.png.
int RunHvCommand(const std::vector<std::string>& args, std::ostream& out);

}  // namespace proprotor::scenarios
