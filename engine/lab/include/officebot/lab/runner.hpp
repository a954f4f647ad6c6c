#pragma once
/// \file Running a plan: a thread pool over the trials (each seeded from the experiment seed and
/// its index only), optionally a shard (--shard i/N) or one of several MPI ranks; the results store
/// (runs/<experiment>/<variant>/<index>/result.json, written atomically, skipped by --resume);
/// results.json and the report, written last and only when every trial is done.
///
/// Layout of a results folder (docs/experiments.md §4):
///   plan.json            the plan being run (resume and merge check it)
///   .incomplete          present until results.json and the report are whole
///   runs/<run id>/       result.json + the kind's artefacts (trace.csv, ...)
///   shard-<i>-of-<N>.json  a shard's manifest (shard runs only)
///   results.json, provenance.json, figures/*.png, report.md, report.html
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "officebot/lab/cluster.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::lab {

/// A slice of the plan's trials: those whose global index g has g mod count == index.
struct Shard {
  int index = 0;
  int count = 1;
  /// "i/N" with 0 <= i < N; throws std::invalid_argument with what was expected.
  static Shard parse(std::string_view text);
};

struct RunOptions {
  std::filesystem::path out;
  /// Worker threads per rank; 0 = the hardware's (divided among the ranks of one node under MPI).
  int jobs = 0;
  /// Keep trials whose result.json exists and matches (same experiment, variant, index, seed, params).
  bool resume = false;
  Shard shard;
  /// Show progress on stderr: the bar on a terminal, else a line every progress_every seconds and
  /// one at the end (a Slurm or CI log).
  bool progress = true;
  double progress_every = 10.0;
  /// The top experiment file (its folder is asked for the git commit) and the app's provenance.
  std::filesystem::path experiment_file;
  AppInfo app;
};

struct RunSummary {
  std::size_t total = 0;    ///< trials in the plan
  std::size_t mine = 0;     ///< trials of this shard
  std::size_t ran = 0;      ///< run now (by every rank)
  std::size_t kept = 0;     ///< kept from an earlier run (--resume)
  bool report = false;      ///< results.json and the report were written (not a shard)
  int jobs = 1;
  double wall_seconds = 0;
};

/// Runs the plan into options.out. Every rank of `cluster` calls it; rank 0 writes every file.
/// A folder that holds another plan's results, or any results without --resume, is refused
/// (LoadError naming the folder) before anything is written. An exception from a trial ends the
/// run (the finished trials stay, .incomplete stays).
RunSummary run_plan(const Plan& plan, const Registry& registry, const RunOptions& options, Cluster& cluster);

/// Joins shard folders (or any folders holding runs of the same plan) into `out` and writes
/// results.json and the report, identical to a local run's. Throws when the folders hold different
/// plans or some trial is in none of them.
RunSummary merge_results(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs,
                         const Registry& registry, const AppInfo& app);

}  // namespace officebot::lab
