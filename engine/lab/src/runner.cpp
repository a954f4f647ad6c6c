// The runner: trials over threads, shards and MPI ranks; the results store; the final write.
#include "officebot/lab/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "officebot/core/error.hpp"
#include "officebot/core/progress.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/lab/tables.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kTagResult = 1;
constexpr int kTagDone = 2;
constexpr const char* kIncomplete = ".incomplete";

// --- framing of an MPI message: strings as (8-byte little-endian length, bytes) ---------------

std::string pack(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) {
    for (int i = 0; i < 8; ++i) out += static_cast<char>((static_cast<std::uint64_t>(p.size()) >> (8 * i)) & 0xff);
    out += p;
  }
  return out;
}

std::vector<std::string> unpack(const std::string& bytes) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < bytes.size()) {
    if (at + 8 > bytes.size()) throw std::runtime_error("a truncated MPI message");
    std::uint64_t n = 0;
    for (int i = 0; i < 8; ++i) n |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    at += 8;
    if (n > bytes.size() - at) throw std::runtime_error("a truncated MPI message");
    out.push_back(bytes.substr(at, n));
    at += n;
  }
  return out;
}

// --- the store -----------------------------------------------------------------------------

struct Expected {
  std::string experiment, variant, run;
  int index = 0;
  std::uint64_t seed = 0;
  const json* params = nullptr;
};

Expected expected(const Plan& plan, const TrialRef& r) {
  const Experiment& e = plan.experiments[r.experiment];
  const Variant& v = e.variants[r.variant];
  return {e.name, v.name, run_id(e, v, r.index), r.index, e.trial_seed(v, r.index), &v.params};
}

// The stored result of a trial if it is there, whole and of this very trial.
std::optional<json> stored_result(const fs::path& dir, const Expected& x) {
  const fs::path file = dir / "runs" / x.run / "result.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    json j = json::parse(read_text(file));
    if (j.value("experiment", "") != x.experiment || j.value("variant", "") != x.variant || j.value("index", -1) != x.index ||
        j.value("seed", std::uint64_t{0}) != x.seed || j.value("run", "") != x.run || !j.contains("params") ||
        j.at("params") != *x.params || !j.contains("metrics")) {
      return std::nullopt;
    }
    return j;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string incomplete_text(const std::string& what) {
  return "This folder is NOT a complete officebot report: " + what +
         "\nresults.json and report.html are written, and this file removed, only when every trial is done.\n";
}

// Checks the output folder and claims it for this plan: plan.json, .incomplete, no stale report.
void claim(const fs::path& out, const std::string& plan_text, bool resume, const std::string& how) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw LoadError({out.string(), 0, 0}, "exists and is not a folder");
  const fs::path plan_file = out / "plan.json";
  if (fs::exists(plan_file, ec)) {
    if (!resume) {
      throw LoadError({out.string(), 0, 0},
                      "holds the results of an earlier run; add --resume to continue it, or choose another --out");
    }
    if (read_text(plan_file) != plan_text) {
      throw LoadError({out.string(), 0, 0},
                      "holds the results of a different plan (the experiment files or their parameters changed); "
                      "choose another --out");
    }
  } else if (fs::exists(out, ec) && !fs::is_empty(out, ec)) {
    throw LoadError({out.string(), 0, 0}, "is not empty and holds no officebot results; choose an empty or new folder");
  }
  fs::create_directories(out / "runs");
  write_atomically(out / kIncomplete, incomplete_text(how));
  for (const char* stale : {"results.json", "trials.csv", "provenance.json", "report.md", "report.html"}) fs::remove(out / stale, ec);
  fs::remove_all(out / "figures", ec);
  write_atomically(plan_file, plan_text);
}

// Copies a run folder's files into place, result.json last (it marks the run as done).
void install_run(const fs::path& out, const std::string& run, const std::vector<std::pair<std::string, std::string>>& files,
                 const std::string& result_text) {
  const fs::path dir = out / "runs" / run;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, bytes] : files) {
    if (!is_safe_relative_path(name) || name == "result.json") throw std::runtime_error("unsafe artefact name '" + name + "'");
    fs::create_directories((dir / name).parent_path());
    write_atomically(dir / name, bytes);
  }
  write_atomically(dir / "result.json", result_text);
}

// results.json, provenance.json, the report; then .incomplete goes.
void finish(const fs::path& out, const json& plan_json, const Registry& registry, json provenance) {
  const Plan plan = Plan::from_json(plan_json);
  std::vector<json> trials;
  for (const auto& r : plan.trials()) {
    const Expected x = expected(plan, r);
    auto j = stored_result(out, x);
    if (!j) throw std::runtime_error("trial " + x.run + " has no valid result.json in " + out.string());
    trials.push_back(std::move(*j));
  }
  json results;
  results["format"] = "officebot-results/1";
  results["complete"] = true;
  results["plan"] = plan_json;
  results["tables"] = compute_tables(plan, trials);
  results["trials"] = std::move(trials);
  write_atomically(out / "results.json", results.dump(1) + "\n");
  write_atomically(out / "provenance.json", provenance.dump(1) + "\n");
  write_report(out, registry);
  fs::remove(out / kIncomplete);
}

// --- progress ------------------------------------------------------------------------------

class Progress {
 public:
  Progress(std::size_t total, std::size_t done, bool enabled, double every)
      : total_(total), done_(done), enabled_(enabled), tty_(::isatty(2) == 1), lines_(total, "trials", every),
        start_(Clock::now()) {}
  void add(double steps) {
    ++done_;
    ++ran_;
    steps_ += steps;
  }
  void draw(bool last = false) {
    if (!enabled_) return;
    // Not a terminal (a Slurm or CI log, a pipe): a plain line every few seconds and at the end.
    if (!tty_) {
      lines_.update(done_, ran_, steps_);
      return;
    }
    const auto now = Clock::now();
    if (!last && now - drawn_ < std::chrono::milliseconds(100)) return;
    drawn_ = now;
    const double t = std::chrono::duration<double>(now - start_).count();
    constexpr int kWidth = 30;
    const int filled = total_ == 0 ? kWidth : static_cast<int>(kWidth * done_ / total_);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    char eta[32] = "--:--";
    if (ran_ > 0 && done_ < total_) {
      const long s = static_cast<long>(t / static_cast<double>(ran_) * static_cast<double>(total_ - done_));
      std::snprintf(eta, sizeof eta, "%ld:%02ld", s / 60, s % 60);
    } else if (done_ >= total_) {
      std::snprintf(eta, sizeof eta, "0:00");
    }
    const double rate = t > 0 ? steps_ / t : 0;
    std::fprintf(stderr, "\r[%s] %zu/%zu trials  %.3g steps/s  ETA %s\x1b[K%s", bar.c_str(), done_, total_, rate, eta,
                 last ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  std::size_t total_, done_, ran_ = 0;
  double steps_ = 0;
  bool enabled_, tty_;
  ProgressLines lines_;
  Clock::time_point start_, drawn_{};
};

double steps_of(const json& result) {
  const json* s = metric_at(result.at("metrics"), "steps");
  return s != nullptr && s->is_number() ? s->get<double>() : 0;
}

int default_jobs(int ranks) {
  int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (ranks > 1) {
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const int per_node = local != nullptr ? std::max(1, std::atoi(local)) : 1;
    hw = std::max(1, hw / per_node);
  }
  return hw;
}

// One finished trial on its way to the root.
struct Done {
  std::string result_text;
  std::vector<std::pair<std::string, std::string>> files;  // non-root ranks only
  double steps = 0;
};


// One rank's run of a plan (run_plan): which trials it runs (select), the worker threads that
// run them (work, run_trial), this thread's loop that moves their results to the root and draws
// the progress (pump), and the root's final write (conclude).
class PlanRun {
 public:
  PlanRun(const Plan& plan, const Registry& registry, const RunOptions& options, Cluster& cluster)
      : plan_(plan),
        registry_(registry),
        options_(options),
        cluster_(cluster),
        started_(Clock::now()),
        plan_json_(plan.to_json()),
        plan_text_(plan_json_.dump(1) + "\n"),
        out_(options.out),
        root_(cluster.root()),
        refs_(plan.trials()) {
    summary_.total = refs_.size();
  }

  RunSummary run() {
    // Every rank must have read the same plan.
    std::string hash = sha256_hex(plan_text_);
    cluster_.broadcast(hash);
    if (hash != sha256_hex(plan_text_)) {
      throw std::runtime_error("rank " + std::to_string(cluster_.rank()) + " read a different plan than rank 0");
    }
    select();
    // Non-root ranks write their artefacts into a scratch folder and send them to the root.
    scratch_ = root_ ? out_ : fs::temp_directory_path() / ("officebot-rank" + std::to_string(cluster_.rank()) + "-" +
                                                           std::to_string(::getpid()));
    const int jobs = std::max(1, std::min<int>(options_.jobs > 0 ? options_.jobs : default_jobs(cluster_.size()),
                                               static_cast<int>(std::max<std::size_t>(work_.size(), 1))));
    summary_.jobs = options_.jobs > 0 ? options_.jobs : jobs;
    running_ = jobs;

    Progress progress(root_ ? summary_.mine : 0, summary_.kept, root_ && options_.progress, options_.progress_every);
    std::vector<std::thread> threads;
    for (int i = 0; i < jobs && !work_.empty(); ++i) threads.emplace_back([this] { work(); });
    if (work_.empty()) running_ = 0;
    try {
      pump(progress);
    } catch (...) {
      {
        const std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      stop_ = true;
    }
    for (auto& t : threads) t.join();
    if (error_) std::rethrow_exception(error_);
    if (!root_) {
      cluster_.send_to_root("", kTagDone);
      std::error_code ec;
      fs::remove_all(scratch_, ec);
    } else {
      progress.draw(true);
    }
    summary_.wall_seconds = std::chrono::duration<double>(Clock::now() - started_).count();
    if (root_) conclude();
    return summary_;
  }

 private:
  // The root claims the folder and decides which trials are left to run; every rank takes its
  // share of them.
  void select() {
    std::vector<std::size_t> pending;
    std::string pending_text;
    if (root_) {
      const std::string how = options_.shard.count > 1 ? "shard " + std::to_string(options_.shard.index) + "/" +
                                                             std::to_string(options_.shard.count) + " of a run in progress or interrupted"
                                                       : "a run in progress or interrupted (continue it with --resume)";
      claim(out_, plan_text_, options_.resume, how);
      for (std::size_t g = 0; g < refs_.size(); ++g) {
        if (static_cast<int>(g % static_cast<std::size_t>(options_.shard.count)) != options_.shard.index) continue;
        ++summary_.mine;
        if (options_.resume && stored_result(out_, expected(plan_, refs_[g]))) {
          ++summary_.kept;
        } else {
          pending.push_back(g);
        }
      }
      pending_text = json({{"pending", pending}, {"mine", summary_.mine}, {"kept", summary_.kept}}).dump();
    }
    cluster_.broadcast(pending_text);
    if (!root_) {
      const json p = json::parse(pending_text);
      pending = p.at("pending").get<std::vector<std::size_t>>();
      summary_.mine = p.at("mine").get<std::size_t>();
      summary_.kept = p.at("kept").get<std::size_t>();
    }
    for (std::size_t k = 0; k < pending.size(); ++k) {
      if (static_cast<int>(k % static_cast<std::size_t>(cluster_.size())) == cluster_.rank()) work_.push_back(pending[k]);
    }
  }

  using Contexts = std::map<std::pair<const TrialKind*, std::size_t>, std::unique_ptr<WorkerContext>>;

  // One trial: run by its kind (with this thread's context for its experiment), its artefacts
  // checked, its result.json written (root) or packed for the root.
  Done run_trial(const TrialRef& r, Contexts& contexts) const {
    const Experiment& e = plan_.experiments[r.experiment];
    const Variant& v = e.variants[r.variant];
    const TrialKind* kind = registry_.kind(e.kind);
    if (kind == nullptr) throw std::runtime_error("trial kind '" + e.kind + "' is not registered");
    auto& ctx = contexts[{kind, r.experiment}];
    if (!ctx) ctx = kind->make_worker_context(e);
    const std::string id = run_id(e, v, r.index);
    const fs::path run_dir = scratch_ / "runs" / id;
    fs::remove_all(run_dir);
    fs::create_directories(run_dir);
    const Trial trial{e, v, r.index, e.trial_seed(v, r.index), v.params, run_dir};
    TrialResult result = kind->run(trial, ctx.get());
    std::sort(result.artefacts.begin(), result.artefacts.end());
    Done done;
    for (const auto& a : result.artefacts) {
      if (!is_safe_relative_path(a) || a == "result.json") throw std::runtime_error(id + ": unsafe artefact name '" + a + "'");
      if (!fs::is_regular_file(run_dir / a)) throw std::runtime_error(id + ": artefact '" + a + "' was not written");
      if (!root_) done.files.emplace_back(a, read_text(run_dir / a));
    }
    json j;
    j["experiment"] = e.name;
    j["variant"] = v.name;
    j["index"] = r.index;
    j["seed"] = trial.seed;
    j["run"] = id;
    j["params"] = v.params;
    j["metrics"] = std::move(result.metrics);
    j["artefacts"] = result.artefacts;
    done.result_text = j.dump(1) + "\n";
    done.steps = steps_of(j);
    if (root_) {
      write_atomically(run_dir / "result.json", done.result_text);
    } else {
      fs::remove_all(run_dir);
    }
    return done;
  }

  // A worker thread: trials off the shared counter until none is left or the run stops.
  void work() {
    Contexts contexts;
    try {
      while (!stop_) {
        const std::size_t k = next_.fetch_add(1);
        if (k >= work_.size()) break;
        Done done = run_trial(refs_[work_[k]], contexts);
        const std::lock_guard lock(mutex_);
        outbox_.push_back(std::move(done));
        wake_.notify_all();
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
    }
    contexts.clear();  // on this thread
    const std::lock_guard lock(mutex_);
    --running_;
    wake_.notify_all();
  }

  // This thread moves results along (it alone talks MPI) and draws the progress bar, until the
  // workers (and, on the root, every other rank) are done.
  void pump(Progress& progress) {
    int ranks_done = 0;
    while (true) {
      std::deque<Done> batch;
      bool workers_done = false;
      {
        std::unique_lock lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(50), [&] { return !outbox_.empty() || running_ == 0; });
        batch.swap(outbox_);
        workers_done = running_ == 0;
        if (error_) break;
      }
      for (auto& d : batch) {
        ++summary_.ran;
        if (root_) {
          progress.add(d.steps);
        } else {
          std::vector<std::string> parts{d.result_text};
          for (auto& [name, bytes] : d.files) parts.push_back(name), parts.push_back(std::move(bytes));
          cluster_.send_to_root(pack(parts), kTagResult);
        }
      }
      if (root_) {
        ranks_done += receive(progress);
        progress.draw();
      }
      if (workers_done && batch.empty() && (!root_ || ranks_done == cluster_.size() - 1)) break;
    }
  }

  // The root: the other ranks' results that have come in, installed; returns how many ranks said
  // they are done.
  int receive(Progress& progress) {
    int done = 0;
    while (auto m = cluster_.poll()) {
      if (m->tag == kTagDone) {
        ++done;
        continue;
      }
      const auto parts = unpack(m->bytes);
      if (parts.empty() || parts.size() % 2 != 1) throw std::runtime_error("a malformed result from rank " + std::to_string(m->source));
      const json j = json::parse(parts[0]);
      const std::string run = j.at("run").get<std::string>();
      if (!is_safe_relative_path(run)) throw std::runtime_error("an unsafe run id from rank " + std::to_string(m->source));
      std::vector<std::pair<std::string, std::string>> files;
      for (std::size_t i = 1; i + 1 < parts.size(); i += 2) files.emplace_back(parts[i], parts[i + 1]);
      install_run(out_, run, files, parts[0]);
      ++summary_.ran;
      progress.add(steps_of(j));
    }
    return done;
  }

  // The root's final write: a shard's manifest, or results.json, provenance and the report.
  void conclude() {
    json prov = collect_provenance(plan_, options_.experiment_file, options_.app);
    prov["jobs"] = summary_.jobs;
    prov["ranks"] = cluster_.size();
    prov["resumed"] = summary_.kept;
    prov["shard"] = std::to_string(options_.shard.index) + "/" + std::to_string(options_.shard.count);
    if (options_.shard.count > 1) {
      prov["wall_seconds"] = summary_.wall_seconds;
      std::vector<std::size_t> mine;
      for (std::size_t g = 0; g < refs_.size(); ++g) {
        if (static_cast<int>(g % static_cast<std::size_t>(options_.shard.count)) == options_.shard.index) mine.push_back(g);
      }
      const json manifest = {{"format", "officebot-shard/1"}, {"plan_sha256", sha256_hex(plan_text_)},
                             {"shard", prov["shard"]},       {"trials", mine},
                             {"provenance", prov}};
      const std::string name = "shard-" + std::to_string(options_.shard.index) + "-of-" + std::to_string(options_.shard.count) + ".json";
      write_atomically(out_ / name, manifest.dump(1) + "\n");
      write_atomically(out_ / kIncomplete, incomplete_text("shard " + prov["shard"].get<std::string>() +
                                                           " is done; join all shards with `officebot merge OUT DIR...`"));
      return;
    }
    prov["wall_seconds"] = std::chrono::duration<double>(Clock::now() - started_).count();
    finish(out_, plan_json_, registry_, prov);
    summary_.report = true;
    summary_.wall_seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  }

  const Plan& plan_;
  const Registry& registry_;
  const RunOptions& options_;
  Cluster& cluster_;
  const Clock::time_point started_;
  const json plan_json_;
  const std::string plan_text_;
  const fs::path& out_;
  const bool root_;
  const std::vector<TrialRef> refs_;
  RunSummary summary_;
  std::vector<std::size_t> work_;      ///< this rank's trials, indices into refs_
  fs::path scratch_;
  // Shared by the workers and this thread.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Done> outbox_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  int running_ = 0;
};
}  // namespace

Shard Shard::parse(std::string_view text) {
  const auto slash = text.find('/');
  auto number = [](std::string_view s, int& out) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
    out = std::stoi(std::string(s));
    return true;
  };
  Shard s;
  if (slash == std::string_view::npos || !number(text.substr(0, slash), s.index) || !number(text.substr(slash + 1), s.count) ||
      s.count < 1 || s.index >= s.count) {
    throw std::invalid_argument("'" + std::string(text) + "': expected i/N with 0 <= i < N, e.g. 0/4");
  }
  return s;
}

RunSummary run_plan(const Plan& plan, const Registry& registry, const RunOptions& options, Cluster& cluster) {
  return PlanRun(plan, registry, options, cluster).run();
}

RunSummary merge_results(const fs::path& out, const std::vector<fs::path>& dirs, const Registry& registry, const AppInfo& app) {
  const auto started = Clock::now();
  if (dirs.empty()) throw std::invalid_argument("merge: no folders to join");
  std::string plan_text;
  for (const auto& d : dirs) {
    const fs::path p = d / "plan.json";
    if (!fs::is_regular_file(p)) throw LoadError({d.string(), 0, 0}, "holds no plan.json: not an officebot results folder");
    const std::string text = read_text(p);
    if (plan_text.empty()) {
      plan_text = text;
    } else if (text != plan_text) {
      throw LoadError({d.string(), 0, 0}, "holds the results of a different plan than " + dirs.front().string());
    }
  }
  const json plan_json = json::parse(plan_text);
  const Plan plan = Plan::from_json(plan_json);
  claim(out, plan_text, true, "a merge in progress or interrupted");

  RunSummary summary;
  const auto refs = plan.trials();
  summary.total = summary.mine = refs.size();
  std::vector<std::string> missing;
  json merged = json::array();
  std::error_code ec;
  for (const auto& d : dirs) {
    for (const auto& entry : fs::directory_iterator(d, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("shard-", 0) == 0 && entry.path().extension() == ".json") {
        merged.push_back(json::parse(read_text(entry.path())).value("provenance", json::object()));
      }
    }
  }
  for (const auto& r : refs) {
    const Expected x = expected(plan, r);
    bool found = false;
    for (const auto& d : dirs) {
      auto j = stored_result(d, x);
      if (!j) continue;
      found = true;
      if (fs::equivalent(d, out, ec)) break;
      // Copy the run's artefacts, then its result.json.
      std::vector<std::pair<std::string, std::string>> files;
      for (const auto& a : j->at("artefacts")) {
        const std::string name = a.get<std::string>();
        if (!is_safe_relative_path(name)) throw std::runtime_error(x.run + ": unsafe artefact name '" + name + "'");
        files.emplace_back(name, read_text(d / "runs" / x.run / name));
      }
      install_run(out, x.run, files, read_text(d / "runs" / x.run / "result.json"));
      break;
    }
    if (!found) missing.push_back(x.run);
  }
  if (!missing.empty()) {
    throw std::runtime_error(std::to_string(missing.size()) + " of " + std::to_string(refs.size()) +
                             " trials are in none of the folders (the first: " + missing.front() +
                             "); run the missing shards, then merge again");
  }
  json prov = merged.empty() ? collect_provenance(plan, dirs.front() / "plan.json", app) : merged.front();
  double wall = 0;
  for (const auto& m : merged) wall += m.value("wall_seconds", 0.0);
  prov["wall_seconds"] = wall;
  prov["merged_from"] = merged;
  prov["command"] = app.command;
  finish(out, plan_json, registry, prov);
  summary.report = true;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return summary;
}

}  // namespace officebot::lab
