#pragma once
// Shared by the planner tests: the shipped data, the abstract office, record filters.
#include <algorithm>
#include <string>
#include <vector>

#include "officebot/planner/abstract_episode.hpp"
#include "officebot/planner/planner.hpp"
#include "officebot/planner/task_file.hpp"

namespace officebot::planner::test {

inline std::string repo(const std::string& rel) { return std::string(OFFICEBOT_SOURCE_DIR) + "/" + rel; }

inline BehaviourLibrary shipped_library() { return BehaviourLibrary::load(repo("assets/library/library.yaml")); }
inline PlannerSettings shipped_settings() { return PlannerSettings::load(repo("assets/library/planner.yaml")); }
inline TaskFile table1() { return TaskFile::load(repo("experiments/paper/tasks/table1.yaml")); }
inline const std::vector<int> kRooms{1, 2, 3, 4};

/// The abstract office used for the worked examples: rooms 1, 2 north and 3, 4 south of the
/// corridor, as in assets/office/generate_office.py. travel[a][b] = steps of go-to-room b from
/// room a (row = from, column = to; 0 = corridor): across the corridor 150, along it 200,
/// diagonally 250, corridor to any room 100.
inline AbstractWorld office() {
  AbstractWorld w;
  w.travel = {{0, 100, 100, 100, 100},
              {100, 0, 200, 150, 250},
              {100, 200, 0, 250, 150},
              {100, 150, 250, 0, 200},
              {100, 250, 150, 200, 0}};
  w.fetch_steps = 50;
  w.deliver_steps = 50;
  w.start_room = kCorridor;
  w.max_steps = 20000;
  return w;
}

inline std::vector<std::string> texts(const std::vector<TraceRecord>& rs, RecordKind k) {
  std::vector<std::string> out;
  for (const auto& r : rs) {
    if (r.kind == k) out.push_back(r.text);
  }
  return out;
}

inline bool has_text(const std::vector<TraceRecord>& rs, RecordKind k, const std::string& text) {
  const auto t = texts(rs, k);
  return std::find(t.begin(), t.end(), text) != t.end();
}

/// Row of task `id` in a queue listing.
inline const QueueRow& row(const std::vector<QueueRow>& rows, TaskId id) {
  return *std::find_if(rows.begin(), rows.end(), [id](const QueueRow& r) { return r.task == id; });
}

}  // namespace officebot::planner::test
