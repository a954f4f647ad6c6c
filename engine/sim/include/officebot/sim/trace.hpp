#pragma once
/// \file The trace: one CSV row per step (docs/formats.md lists the columns).
#include <ostream>

#include "officebot/sim/step.hpp"

namespace officebot::sim {

/// Writes trace.csv rows; numbers are printed with fixed precision, so equal episodes give
/// byte-identical files.
class CsvTrace : public StepObserver {
 public:
  explicit CsvTrace(std::ostream& out);
  void on_step(const StepRecord& record) override;

 private:
  std::ostream& out_;
};

}  // namespace officebot::sim
