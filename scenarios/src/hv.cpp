// The H-V diagram sweep (see hv.h).
#include "proprotor/scenarios/hv.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>
#include <tuple>

#include "proprotor/scenarios/cli.h"
#include "proprotor/scenarios/fan_plot.h"
#include "proprotor/scenarios/interrupt.h"
#include "proprotor/scenarios/maneuver.h"
#include "proprotor/scenarios/units.h"
#include "proprotor/scenarios/vehicle_loader.h"
#include "scenario_file.h"
#include "yaml_checked.h"

namespace proprotor::scenarios {

HvSweep LoadHvSweep(const std::string& path) {
  using yaml::Bounds;
  using yaml::MapReader;
  const yaml::YamlDocument doc = yaml::YamlDocument::FromFile(path);
  const MapReader root = doc.Root();
  HvSweep s;
  s.source_file = path;
  s.name = root.String("name");
  if (root.Has("description")) (void)root.String("description");
  s.speeds_kt = root.NumberList("speeds_kt", Bounds::Closed(0, 350), "kt");
  for (size_t i = 1; i < s.speeds_kt.size(); ++i)
    if (!(s.speeds_kt[i] > s.speeds_kt[i - 1]))
      root.FailElement("speeds_kt", i, "expected increasing speeds (after " + yaml::FormatNumber(s.speeds_kt[i - 1]) + " kt)");
  if (root.Has("parallel_chains"))
    s.parallel_chains = static_cast<int>(root.Integer("parallel_chains", Bounds::Closed(1, 64), ""));
  const MapReader modes = root.Map("modes");
  auto resolve = [&](const std::string& file) { return ResolveRelativeTo(path, file); };
  std::map<std::string, std::string> names;  // maneuver name -> where hv.yaml names its file
  for (const char* name : {"helicopter", "dnac"}) {
    if (!modes.Has(name)) continue;
    const MapReader m = modes.Map(name);
    HvMode mode;
    mode.name = name;
    if (m.Has("rto_lower")) mode.rto_lower = resolve(m.String("rto_lower"));
    if (m.Has("rto_upper")) mode.rto_upper = resolve(m.String("rto_upper"));
    if (m.Has("cto")) mode.cto = resolve(m.String("cto"));
    m.Finish();
    for (const std::string* f : {&mode.rto_lower, &mode.rto_upper, &mode.cto})
      if (!f->empty() && !std::filesystem::exists(*f)) m.FailHere("maneuver file not found: " + *f);
    if (mode.rto_lower.empty() && mode.rto_upper.empty() && mode.cto.empty())
      m.FailHere("expected at least one of rto_lower, rto_upper, cto (maneuver files)");
    // A file in the wrong place would draw a wrong diagram without a word: each branch has its
    // objective, each mode its controls, and each file its own name (its points are kept under
    // points/<name>_<speed>kt, and read back as warm starts).
    for (const auto& [key, file] : {std::pair<std::string, std::string>{"rto_lower", mode.rto_lower},
                                    {"rto_upper", mode.rto_upper},
                                    {"cto", mode.cto}}) {
      if (file.empty()) continue;
      const Maneuver man = LoadManeuver(file);
      const bool lower = key == "rto_lower";
      if (man.initial_height_sign != (lower ? -1.0 : 1.0))
        m.Fail(key, file + " " + (lower ? "minimizes" : "maximizes") + " H(0); the " +
                        (lower ? "lower branch maximizes it" : "upper-branch candidates minimize it") +
                        " (initial_height.objective: " + (lower ? "maximize" : "minimize") + ")");
      const bool nacelle = std::any_of(man.controls.begin(), man.controls.end(),
                                       [](const ManeuverControl& c) { return c.name == "nacelle"; });
      if (nacelle != (mode.name == "dnac"))
        m.Fail(key, file + (nacelle ? " has a" : " has no") + " nacelle control; the " + mode.name + " mode's files " +
                        (nacelle ? "fly with the nacelles at the trim's angle" : "have one (controls.nacelle)"));
      const std::string where = "modes." + mode.name + "." + key;
      const auto [it, added] = names.emplace(man.name, where);
      if (!added)
        m.Fail(key, file + " has the maneuver name '" + man.name + "' of " + it->second +
                        "'s file; each branch and mode needs a file of its own name (points/<name>_<speed>kt)");
    }
    s.modes.push_back(mode);
  }
  modes.Finish();
  if (s.modes.empty()) modes.FailHere("expected 'helicopter' and/or 'dnac'");
  root.Finish();
  return s;
}

namespace {

/// One hv.csv row.
struct HvRow {
  double speed_kt = 0;
  std::string branch;  // lower, upper_rto, upper_cto, upper
  bool dnac = false;
  std::string status;
  double H0_m = NAN;
  std::string maneuver;
  double Tf_s = NAN;
  int iterations = 0;
  double wall_s = 0;
  /// BoxBoundsReached, ';'-separated: a lower-branch H0 on H0_max or Tf_max is a height the
  /// branch is at or above, not the branch.
  std::string on_bound;
};

const char* kHeader = "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s,on_bound";
/// The header before on_bound (2026-12-24): such files are read and rewritten with the new one.
const char* kHeaderWithoutBound = "speed_kt,branch,dnac,status,H0_m,maneuver,Tf_s,iterations,wall_s";

bool Finished(const std::string& status) { return status == "converged" || status == "acceptable"; }
/// Stopped by a limit or by hand: a rerun continues the point from its own solution.json.
bool Resumable(const std::string& status) {
  return status == "time_limit" || status == "iteration_limit" || status == "interrupted";
}

std::string RowText(const HvRow& r) {
  std::ostringstream s;
  s << std::setprecision(10) << r.speed_kt << ',' << r.branch << ',' << (r.dnac ? 1 : 0) << ',' << r.status << ','
    << r.H0_m << ',' << r.maneuver << ',' << r.Tf_s << ',' << r.iterations << ',' << r.wall_s << ',' << r.on_bound;
  return s.str();
}

/// The rows of an hv.csv; `old_header` set when it has the header without on_bound; `skipped`
/// the line numbers that are not rows (one cut by an interruption, an edit).
std::vector<HvRow> ReadRows(const std::string& path, bool* old_header, std::vector<int>* skipped) {
  std::vector<HvRow> rows;
  std::ifstream f(path);
  std::string line;
  *old_header = false;
  if (!std::getline(f, line)) return rows;
  *old_header = line == kHeaderWithoutBound;
  if (line != kHeader && !*old_header)
    throw std::runtime_error("hv: " + path + " has another header than '" + kHeader + "'; move it away");
  const size_t columns = *old_header ? 9 : 10;
  for (int number = 2; std::getline(f, line); ++number) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    std::string item;
    while (std::getline(ss, item, ',')) c.push_back(item);
    if (!line.empty() && line.back() == ',') c.emplace_back();  // getline drops an empty last field
    if (c.size() != columns) {
      skipped->push_back(number);
      continue;
    }
    HvRow r;
    try {
      r.speed_kt = std::stod(c[0]);
      r.branch = c[1];
      r.dnac = c[2] == "1";
      r.status = c[3];
      r.H0_m = std::stod(c[4]);
      r.maneuver = c[5];
      r.Tf_s = std::stod(c[6]);
      r.iterations = std::stoi(c[7]);
      r.wall_s = std::stod(c[8]);
      if (columns == 10) r.on_bound = c[9];
    } catch (const std::exception&) {
      skipped->push_back(number);
      continue;
    }
    rows.push_back(r);
  }
  return rows;
}

/// A sweep along the speeds of one maneuver file.
struct Chain {
  const HvMode* mode;
  std::string branch;
  std::string file;
  enum State { kNotStarted, kRunning, kEnded } state = kNotStarted;
  double reached_kt = -1;  // the highest speed recorded or skipped in this run
};

class Sweep {
 public:
  Sweep(const HvSweep& s, std::string dir, std::ostream& out) : s_(s), dir_(std::move(dir)), out_(out) {
    csv_ = dir_ + "/hv.csv";
    bool old_header = false;
    std::vector<int> skipped;
    const std::vector<HvRow> previous = ReadRows(csv_, &old_header, &skipped);
    for (int line : skipped)
      out_ << "hv: " << csv_ << " line " << line << " is not a row of " << (old_header ? 9 : 10)
           << " fields (cut by an interruption?): ignored\n";
    for (HvRow r : previous) {
      // hv.csv holds 10 digits: a row is of the sweep's speed that prints as its speed.
      for (double v : s_.speeds_kt)
        if (std::abs(r.speed_kt - v) <= 1e-9 * std::max(1.0, std::abs(v))) r.speed_kt = v;
      Record(r, false);
    }
    const bool fresh = !std::filesystem::exists(csv_) || std::filesystem::file_size(csv_) == 0;
    if (fresh || old_header) {
      std::ofstream f(csv_);
      f << kHeader << '\n';
      for (const HvRow& r : previous) f << RowText(r) << '\n';
    } else if (std::ifstream last(csv_, std::ios::ate); last.seekg(-1, std::ios::end) && last.get() != '\n') {
      std::ofstream(csv_, std::ios::app) << '\n';  // a line cut short: the next row starts a line of its own
    }
    for (const HvMode& m : s_.modes) {
      if (!m.rto_lower.empty()) chains_.push_back({&m, "lower", m.rto_lower});
      if (!m.rto_upper.empty()) chains_.push_back({&m, "upper_rto", m.rto_upper});
      if (!m.cto.empty()) chains_.push_back({&m, "upper_cto", m.cto});
    }
    // Bad files fail here, not in a worker. A row of hv.csv solved with another maneuver than the
    // file now names for its branch (hv.yaml edited since) is not this sweep's: it is solved again.
    std::map<std::pair<std::string, bool>, std::string> names;  // (branch, dnac) -> maneuver name
    for (const Chain& c : chains_) names[{c.branch, c.mode->name == "dnac"}] = LoadManeuver(c.file).name;
    for (auto it = rows_.begin(); it != rows_.end();) {
      const HvRow& r = it->second;
      auto named = [&](const std::string& b) {
        const auto n = names.find({b, r.dnac});
        return n != names.end() && n->second == r.maneuver;
      };
      if (r.branch == "upper" ? named("upper_rto") || named("upper_cto") : named(r.branch)) {
        ++it;
        continue;
      }
      out_ << "hv: " << csv_ << ": the " << r.branch << (r.dnac ? " DNAC" : "") << " row at " << r.speed_kt
           << " kt is of maneuver '" << r.maneuver << "', not of this sweep's file: solved again\n";
      it = rows_.erase(it);
    }
    total_ = static_cast<int>(chains_.size() * s_.speeds_kt.size());
    for (const HvMode& m : s_.modes)
      for (double v : s_.speeds_kt) CombineUpper(m, v);  // before any worker: no lock needed
  }

  int Run() {
    std::vector<std::thread> workers;
    const int n = std::min<int>(s_.parallel_chains, static_cast<int>(chains_.size()));
    threads_per_solve_ = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, n));
    for (int w = 0; w < n; ++w)
      workers.emplace_back([this] {
        for (;;) {
          size_t k;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            if (next_chain_ >= chains_.size()) return;
            k = next_chain_++;
            chains_[k].state = Chain::kRunning;
          }
          try {
            RunChain(chains_[k]);
          } catch (const std::exception& e) {  // e.g. the vehicle file: the other chains go on
            std::lock_guard<std::mutex> lock(mutex_);
            ++failed_;
            out_ << "hv: " << chains_[k].file << ": " << e.what() << '\n' << std::flush;
          }
          std::lock_guard<std::mutex> lock(mutex_);
          chains_[k].state = Chain::kEnded;
          changed_.notify_all();
        }
      });
    for (auto& t : workers) t.join();
    return failed_ + stopped_ > 0 ? 1 : 0;  // the diagram is incomplete
  }

 private:
  using Key = std::tuple<double, std::string, bool>;

  void Record(const HvRow& r, bool append) {
    rows_[Key{r.speed_kt, r.branch, r.dnac}] = r;
    changed_.notify_all();
    if (append) {
      std::ofstream f(csv_, std::ios::app);
      f << RowText(r) << '\n' << std::flush;
    }
  }

  const HvRow* Get(double v, const std::string& branch, bool dnac) const {
    const auto it = rows_.find(Key{v, branch, dnac});
    return it == rows_.end() ? nullptr : &it->second;
  }

  /// The "upper" row once every upper candidate of the mode has converged at v (mutex held, or
  /// no worker started yet).
  void CombineUpper(const HvMode& m, double v) {
    const bool dnac = m.name == "dnac";
    if (Get(v, "upper", dnac)) return;
    std::optional<HvRow> best;
    for (const auto& [b, file] : {std::pair<std::string, std::string>{"upper_rto", m.rto_upper}, {"upper_cto", m.cto}}) {
      if (file.empty()) continue;
      const HvRow* r = Get(v, b, dnac);
      if (!r || !Finished(r->status)) return;
      if (!best || r->H0_m > best->H0_m) best = *r;
    }
    if (!best) return;
    best->branch = "upper";
    Record(*best, true);
  }

  /// Why the chain of `branch` in mode m starts no point at v, empty when it goes on (mutex held):
  /// - the branches met at a speed below v: lower at or above upper, within `tol` (m; the upper
  ///   points are searched above the lower branch, so where they meet the upper one ends on that
  ///   bound, a hair above it);
  /// - the lower branch ended on its file's H0_max bound at a speed below v, or at v itself for
  ///   the upper branch: every height under the box lands there, so there is no avoid region
  ///   (XV-15, 20 kt: a steady one-engine descent of 2.71 m/s, docs/maneuvers.md) and no upper
  ///   branch to find. A lower point on Tf_max only is a height the branch is at or above (a
  ///   longer maneuver may land from higher), so it counts for the meeting test alone;
  /// - for DNAC, the helicopter lower branch on its H0_max bound at v or below: DNAC can hold the
  ///   nacelles at the trim's angle and fly the helicopter landing, so every height under that box
  ///   lands with DNAC too, and not even the DNAC lower point at that speed is solved.
  std::string Ended(const HvMode& m, double v, const std::string& branch, double tol) const {
    const bool dnac = m.name == "dnac";
    for (double u : s_.speeds_kt) {
      if (u > v) break;
      const bool below = u < v;
      auto on_box = [](const HvRow* r) {
        return r && Finished(r->status) && (";" + r->on_bound + ";").find(";H0_max;") != std::string::npos;
      };
      const HvRow* lo = Get(u, "lower", dnac);
      const bool own = (below || branch != "lower") && on_box(lo);
      if (own || (dnac && on_box(Get(u, "lower", false)))) {
        std::ostringstream why;
        why << "the " << (own ? m.name : "helicopter") << " lower branch at " << u
            << " kt ended on its file's H0_max bound (every height below it lands" << (own ? "" : ", with DNAC too")
            << ": no avoid region)";
        return why.str();
      }
      const HvRow* up = Get(u, "upper", dnac);
      if (below && lo && up && Finished(lo->status) && Finished(up->status) && lo->H0_m >= up->H0_m - tol) {
        std::ostringstream why;
        why << m.name << " branches met below " << v << " kt";
        return why.str();
      }
    }
    return "";
  }

  /// Waits (mutex held by `lock`) until the chain of `branch` in the helicopter mode (or DNAC) has
  /// recorded or skipped its point at v or has ended, saying `waits` on the log if it must. A
  /// chain only waits for one that comes before it in chains_ (the helicopter chains first, in
  /// each mode the lower one first), which is running or has ended, so no wait is circular.
  void WaitForPoint(bool dnac, const std::string& branch, double v, const std::string& waits, std::unique_lock<std::mutex>& lock) {
    const auto o = std::find_if(chains_.begin(), chains_.end(),
                                [&](const Chain& k) { return (k.mode->name == "dnac") == dnac && k.branch == branch; });
    if (o == chains_.end()) return;
    auto pending = [&] { return o->state == Chain::kRunning && o->reached_kt < v; };
    if (!pending()) return;
    out_ << "hv: " << waits << " at " << v << " kt\n" << std::flush;
    changed_.wait(lock, [&] { return !pending(); });
  }

  static std::string Tag(const std::string& maneuver, double v) {
    std::ostringstream tag;
    tag << maneuver << '_' << std::setprecision(10) << v << "kt";
    return tag.str();
  }

  std::string PointDir(const std::string& maneuver, double v) const { return dir_ + "/points/" + Tag(maneuver, v); }

  /// A point's solution.json, or nothing when there is none or it cannot be read (said on the
  /// log): a damaged file costs that warm start, not the chain (mutex held).
  std::optional<optim::SolveResult> ReadSolution(const std::string& path) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    try {
      return ReadManeuverSolution(path);
    } catch (const std::exception& e) {
      out_ << "hv: " << e.what() << "; not used as a guess\n" << std::flush;
      return std::nullopt;
    }
  }

  /// One solve of a point, written to out_dir; `result` empty when it threw.
  struct Solved {
    HvRow row;
    std::optional<ManeuverResult> result;
  };

  Solved Solve(const multibody::VehicleConfig& vehicle, const Maneuver& m, const std::string& branch, bool dnac, double v,
               const optim::SolveResult* guess, const std::string& out_dir) {
    Solved s;
    s.row.speed_kt = v;
    s.row.branch = branch;
    s.row.dnac = dnac;
    s.row.maneuver = m.name;
    try {
      s.result = SolveManeuver(vehicle, m, guess, nullptr);
      const ManeuverResult& r = *s.result;
      WriteManeuverResult(out_dir, vehicle, m, r);
      s.row.status = r.trim.converged ? optim::to_string(r.solve.status) : "trim_failed";
      s.row.H0_m = r.initial_height_m;
      s.row.Tf_s = r.solve.final_time;
      s.row.iterations = r.solve.iterations;
      s.row.wall_s = r.wall_time_s;
      for (const std::string& b : r.on_bound) s.row.on_bound += (s.row.on_bound.empty() ? "" : ";") + b;
    } catch (const std::exception& e) {
      s.result.reset();
      s.row.status = "error";
      std::lock_guard<std::mutex> lock(mutex_);
      out_ << "hv: " << out_dir << ": " << e.what() << '\n';
    }
    return s;
  }

  void RunChain(Chain& c) {
    const bool dnac = c.mode->name == "dnac";
    Maneuver m = LoadManeuver(c.file);
    const multibody::VehicleConfig vehicle = LoadVehicle(m.vehicle_file);
    m.threads = threads_per_solve_;
    std::optional<optim::SolveResult> previous;
    for (double v : s_.speeds_kt) {
      const std::string tag = Tag(m.name, v);
      const std::string point_dir = PointDir(m.name, v);
      Maneuver mv = m;  // the problem at v
      mv.trim.speed_mps = v * kKnot;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        const HvRow* done = Get(v, c.branch, dnac);
        // An upper point is searched above the lower branch at its speed (below), which may still
        // be solving in a parallel chain.
        if (c.branch != "lower" && !(done && Finished(done->status)))
          WaitForPoint(dnac, "lower", v, tag + " waits for the " + c.mode->name + " lower-branch point", lock);
        // A DNAC point is not solved where the helicopter lower branch ended on its box (Ended):
        // that point is waited for, so whether it is solved does not depend on the chains' timing.
        if (dnac && !(done && Finished(done->status)))
          WaitForPoint(false, "lower", v, tag + " waits for the helicopter lower-branch point", lock);
        if (InterruptFlag().load()) {
          out_ << "hv: interrupted; " << m.name << " starts no new point (a rerun resumes)\n" << std::flush;
          return;
        }
        if (const std::string why = Ended(*c.mode, v, c.branch, m.constraint_tolerance); !why.empty()) {
          out_ << "hv: " << why << "; " << m.name << " stops\n" << std::flush;
          total_ -= static_cast<int>(std::count_if(s_.speeds_kt.begin(), s_.speeds_kt.end(), [&](double u) { return u >= v; }));
          return;
        }
        if (done && Finished(done->status)) {
          ++skipped_;
          c.reached_kt = v;
          changed_.notify_all();
          if (auto own = ReadSolution(point_dir + "/solution.json")) previous = std::move(own);
          continue;
        }
        ++running_;
        // A point stopped by its time or iteration limit or interrupted continues from where it
        // stopped (its own solution.json, multipliers and BFGS matrix included), not from the
        // neighbour again.
        if (done && Resumable(done->status)) {
          if (auto own = ReadSolution(point_dir + "/solution.json")) {
            previous = std::move(own);
            out_ << "hv: " << tag << " continues from its " << done->status << " point\n" << std::flush;
          }
        }
        // Every height up to the lower branch lands (its flights), so a minimization of H(0) that
        // gets there has left the upper branch for those landings (the XV-15 RTO upper at 10 kt,
        // from its neighbour's flight: 3.84 m, a 2-s landing; docs/maneuvers.md). The upper
        // branch is searched above it; an upper point on that bound means the branches met.
        if (const HvRow* lo = Get(v, "lower", dnac);
            c.branch != "lower" && lo && Finished(lo->status) && lo->H0_m > mv.initial_height_lower_m) {
          mv.initial_height_lower_m = std::min(lo->H0_m, mv.initial_height_upper_m);
          mv.initial_height_guess_m = std::max(mv.initial_height_guess_m, mv.initial_height_lower_m);
          out_ << "hv: " << tag << " is searched above the " << c.mode->name << " lower branch: H(0) >= "
               << mv.initial_height_lower_m << " m\n"
               << std::flush;
        }
      }
      Solved point = Solve(vehicle, mv, c.branch, dnac, v, previous ? &*previous : nullptr, point_dir);
      // The DNAC problem can hold the nacelles at the trim's angle, so its optimum is never worse
      // than the helicopter mode's at the same speed; a DNAC point that ends worse than, or fails
      // where, the finished helicopter point did ended in a worse local optimum (hover RTO lower:
      // 11.48 m cold, 12.13 m from the helicopter point; docs/maneuvers.md). It is solved again
      // from the helicopter solution and the better of the two kept (the row's iterations and
      // wall_s are both solves'). "Worse" is by more than the constraint tolerance (1 cm in H).
      if (dnac && !InterruptFlag().load()) {
        std::string seed;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          WaitForPoint(false, c.branch, v, tag + " waits for the helicopter point", lock);
          const HvRow* h = Get(v, c.branch, false);
          // A point stopped by its limit that is already better is continued by a rerun instead
          // (the hover CTO DNAC at its time limit: 45.69 m, the helicopter's 69.03 m).
          const bool failed = !Finished(point.row.status) && !Resumable(point.row.status);
          const bool worse = h && Finished(h->status) &&
                             (failed || mv.initial_height_sign * (point.row.H0_m - h->H0_m) > mv.constraint_tolerance);
          if (worse && std::filesystem::exists(PointDir(h->maneuver, v) + "/solution.json"))
            seed = PointDir(h->maneuver, v) + "/solution.json";
        }
        std::optional<optim::SolveResult> h;
        if (!seed.empty()) {
          std::lock_guard<std::mutex> lock(mutex_);
          out_ << std::fixed << std::setprecision(2) << "hv: " << tag << " " << point.row.status << " H0 "
               << point.row.H0_m << " m, not better than the helicopter mode: solved again from " << seed << '\n'
               << std::defaultfloat << std::setprecision(6) << std::flush;
          h = ReadSolution(seed);
        }
        if (h) {
          Solved again = Solve(vehicle, mv, c.branch, dnac, v, &*h, point_dir + "_from_helicopter");
          const bool better = Finished(again.row.status) &&
                              (!Finished(point.row.status) || mv.initial_height_sign * (again.row.H0_m - point.row.H0_m) < 0);
          const int iterations = point.row.iterations + again.row.iterations;
          const double wall_s = point.row.wall_s + again.row.wall_s;
          if (better) {
            try {
              WriteManeuverResult(point_dir, vehicle, mv, *again.result);
              point = std::move(again);
            } catch (const std::exception& e) {  // point_dir still holds the first solve, its row kept
              std::lock_guard<std::mutex> lock(mutex_);
              out_ << "hv: " << point_dir << ": " << e.what() << "; the first solve is kept\n" << std::flush;
            }
          }
          point.row.iterations = iterations;
          point.row.wall_s = wall_s;
        }
      }
      if (point.result && point.result->solve.success()) previous = point.result->solve;
      HvRow row = point.row;
      std::lock_guard<std::mutex> lock(mutex_);
      --running_;
      ++done_;
      if (Resumable(row.status)) ++stopped_;
      else if (!Finished(row.status)) ++failed_;
      wall_sum_ += row.wall_s;
      c.reached_kt = v;
      Record(row, true);
      CombineUpper(*c.mode, v);
      Progress(tag, row);
    }
  }

  void Progress(const std::string& tag, const HvRow& row) {
    const int left = std::max(0, total_ - done_ - skipped_);
    const double per_point = done_ > 0 ? wall_sum_ / done_ : 0.0;
    const int parallel = std::max(1, std::min<int>(s_.parallel_chains, static_cast<int>(chains_.size())));
    out_ << std::fixed << std::setprecision(1) << "hv: " << tag << ' ' << row.status << " H0 " << row.H0_m << " m"
         << (row.on_bound.empty() ? "" : " on its " + row.on_bound + " bound") << " (" << row.wall_s << " s) | done " << done_ + skipped_ << '/' << total_ << ", running " << running_ << ", stopped "
         << stopped_ << " (a rerun continues them), failed " << failed_ << ", about " << std::setprecision(0) << left * per_point / parallel / 60 << " min left\n"
         << std::defaultfloat << std::setprecision(6) << std::flush;  // the stream's defaults for the next line
  }

  const HvSweep& s_;
  std::string dir_, csv_;
  std::ostream& out_;
  std::vector<Chain> chains_;
  std::map<Key, HvRow> rows_;
  std::mutex mutex_;
  std::condition_variable changed_;  // a row recorded, a point skipped or a chain ended
  size_t next_chain_ = 0;
  int threads_per_solve_ = 1;
  int total_ = 0, done_ = 0, skipped_ = 0, running_ = 0, stopped_ = 0, failed_ = 0;
  double wall_sum_ = 0;
};

}  // namespace

int RunHvCommand(const std::vector<std::string>& args, std::ostream& out) {
  const CliArguments a = ParseCliArguments(args, {"out", "plots"}, "hv");
  const bool plots = FlagOption(a, "plots", true);  // checked before the run, not after it
  if (a.positional.size() != 1)
    throw std::invalid_argument("hv: expected one sweep file, got " + std::to_string(a.positional.size()) +
                                " positional arguments");
  const HvSweep s = LoadHvSweep(a.positional[0]);
  const std::string dir = a.options.count("out") ? a.options.at("out") : "results/hv_" + s.name;
  std::filesystem::create_directories(dir + "/points");
  out << "hv " << s.name << ": " << s.speeds_kt.size() << " speeds, " << s.modes.size() << " modes, results in " << dir
      << "/hv.csv\n"
      << std::flush;
  InstallInterruptHandler();
  Sweep sweep(s, dir, out);
  const int rc = sweep.Run();
  out << "wrote " << dir << "/hv.csv\n";
  if (plots) {
    if (RunPlotScript("plot_hv.py", {dir + "/hv.csv", dir + "/hv.png", "--title", s.name}) != 0)
      out << "warning: plotting failed (scripts/plot_hv.py needs python3-matplotlib); hv.csv is complete\n";
    else
      out << "wrote " << dir << "/hv.png\n";
  }
  return rc;
}

}  // namespace proprotor::scenarios
