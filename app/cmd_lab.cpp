// officebot validate / run / merge / report: experiments as data (engine/lab).
#include <cstdio>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "lab_setup.hpp"
#include "officebot/core/error.hpp"
#include "officebot/lab/cluster.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::app {
namespace {

namespace fs = std::filesystem;

struct LabArgs {
  std::string gl;  // --gl (gl_option)
  std::string file, out, shard = "0/1", dir;
  std::vector<std::string> dirs;
  int jobs = 0;
  bool resume = false, quiet = false;
  double progress_every = 10;
};

std::string command_line(const std::string& name, const LabArgs& a) {
  std::string s = "officebot " + name;
  if (!a.file.empty()) s += " " + a.file;
  if (!a.out.empty()) s += " --out " + a.out;
  if (a.jobs > 0) s += " --jobs " + std::to_string(a.jobs);
  if (a.resume) s += " --resume";
  if (a.shard != "0/1") s += " --shard " + a.shard;
  for (const auto& d : a.dirs) s += " " + d;
  if (!a.gl.empty()) s += " --gl " + a.gl;
  return s;
}

lab::Plan load(const std::string& file, const lab::Registry& registry) { return lab::load_plan(file, registry); }

void run_validate(const LabArgs& a) {
  lab::Registry registry;
  register_lab(registry);
  const lab::Plan plan = load(a.file, registry);
  std::printf("%s: valid\n  plan %s: %zu experiment(s), %zu trial(s)\n", a.file.c_str(), plan.name.c_str(),
              plan.experiments.size(), plan.trials().size());
  for (const auto& e : plan.experiments) {
    std::string variants, tables, figures;
    for (const auto& v : e.variants) variants += (variants.empty() ? "" : ", ") + v.name;
    for (const auto& t : e.tables) tables += (tables.empty() ? "" : ", ") + t.id + " (" + t.type + ")";
    for (const auto& f : e.figures) figures += (figures.empty() ? "" : ", ") + f.id + " (" + f.type + ")";
    std::printf("  experiment %s: kind %s, seed %llu, %zu variant(s) x %d repetition(s): %s\n", e.name.c_str(),
                e.kind.c_str(), static_cast<unsigned long long>(e.seed), e.variants.size(), e.repetitions, variants.c_str());
    std::printf("    tables: %s\n    figures: %s\n", tables.empty() ? "none" : tables.c_str(),
                figures.empty() ? "none" : figures.c_str());
  }
}

void run_run(const LabArgs& a) {
  lab::Registry registry;
  register_lab(registry);
  // Everything is checked before the first file is written (and before MPI starts).
  const lab::Plan plan = load(a.file, registry);
  lab::RunOptions options;
  try {
    options.shard = lab::Shard::parse(a.shard);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--shard", e.what());
  }
  options.out = a.out.empty() ? fs::path("out") / plan.name : fs::path(a.out);
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.progress = !a.quiet;
  options.progress_every = a.progress_every;
  options.experiment_file = a.file;
  options.app = lab_app_info(command_line("run", a));

  lab::Cluster cluster;
  if (cluster.size() > 1 && options.shard.count > 1) {
    throw CLI::ValidationError("--shard", "use either mpirun or --shard, not both");
  }
  lab::RunSummary s;
  try {
    s = lab::run_plan(plan, registry, options, cluster);
  } catch (const std::exception& e) {
    if (cluster.size() < 2) throw;
    std::fprintf(stderr, "officebot: error (rank %d of %d): %s\n", cluster.rank(), cluster.size(), e.what());
    cluster.abort(dynamic_cast<const LoadError*>(&e) != nullptr ? 2 : 1);
  }
  if (!cluster.root() || a.quiet) return;
  const std::string ranks = cluster.size() > 1 ? " on " + std::to_string(cluster.size()) + " MPI ranks" : "";
  std::printf("%zu of %zu trial(s) run, %zu kept from before, in %.2f s with %d thread(s)%s\n", s.ran, s.mine, s.kept,
              s.wall_seconds, s.jobs, ranks.c_str());
  if (s.report) {
    std::printf("report: %s\n", (options.out / "report.html").string().c_str());
  } else {
    std::printf("shard %s done in %s; join the shards with: officebot merge OUT DIR...\n", a.shard.c_str(),
                options.out.string().c_str());
  }
}

void run_merge(const LabArgs& a) {
  lab::Registry registry;
  register_lab(registry);
  std::vector<fs::path> dirs(a.dirs.begin(), a.dirs.end());
  const lab::RunSummary s = lab::merge_results(a.out, dirs, registry, lab_app_info(command_line("merge", a)));
  std::printf("merged %zu trial(s) from %zu folder(s) into %s\nreport: %s\n", s.total, dirs.size(), a.out.c_str(),
              (fs::path(a.out) / "report.html").string().c_str());
}

void run_report(const LabArgs& a) {
  lab::Registry registry;
  register_lab(registry);
  lab::write_report(a.dir, registry);
  std::printf("report: %s\n", (fs::path(a.dir) / "report.html").string().c_str());
}

}  // namespace

void add_lab_commands(CLI::App& app) {
  auto args = std::make_shared<LabArgs>();

  auto* validate = app.add_subcommand("validate", "Check an experiment file (and its includes) without running it");
  validate->add_option("file", args->file, "Experiment file (format officebot-experiment/1)")->required();
  validate->callback([args] { run_validate(*args); });

  auto* run = app.add_subcommand("run", "Run an experiment file: trials on all cores, then results.json and the report");
  run->add_option("file", args->file, "Experiment file (format officebot-experiment/1)")->required();
  run->add_option("--out", args->out, "Results folder (default: out/<plan name>)");
  run->add_option("--jobs,-j", args->jobs, "Worker threads (default: all hardware threads)")->check(CLI::Range(1, 4096));
  run->add_flag("--resume", args->resume, "Continue a run in this folder: keep the trials already stored");
  run->add_option("--shard", args->shard, "Run only trials with index = i mod N (e.g. a Slurm array task), as i/N");
  run->add_flag("--quiet,-q", args->quiet, "No progress and no summary line");
  run->add_option("--progress-every", args->progress_every,
                  "Seconds between progress lines when stderr is not a terminal (a log); one more at the end")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_gl_option(*run, args->gl);
  run->callback([args] {
    (void)gl_option(args->gl);
    run_run(*args);
  });

  auto* merge = app.add_subcommand("merge", "Join shard folders into one results folder with results.json and the report");
  merge->add_option("out", args->out, "The joined results folder")->required();
  merge->add_option("dirs", args->dirs, "Shard folders")->required()->check(CLI::ExistingDirectory);
  add_gl_option(*merge, args->gl);
  merge->callback([args] {
    (void)gl_option(args->gl);
    run_merge(*args);
  });

  auto* report = app.add_subcommand("report", "Rebuild report.md, report.html, trials.csv and the figures from results.json");
  report->add_option("dir", args->dir, "A results folder")->required()->check(CLI::ExistingDirectory);
  add_gl_option(*report, args->gl);
  report->callback([args] {
    (void)gl_option(args->gl);
    run_report(*args);
  });
}

}  // namespace officebot::app
