#include "officebot/sim/trace.hpp"

#include <cstdio>

namespace officebot::sim {

CsvTrace::CsvTrace(std::ostream& out) : out_(out) {
  out_ << "step,time,x,y,theta,odo_x,odo_y,odo_theta,room,left,right";
  for (int i = 0; i < robot::kSensorCount; ++i) out_ << ",ir" << i;
  for (int i = 0; i < robot::kSensorCount; ++i) out_ << ",light" << i;
  out_ << ",object_present,frame\n";
}

void CsvTrace::on_step(const StepRecord& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.4f,%.4f", r.step, r.time, r.pose.x,
                r.pose.y, r.pose.theta, r.odometry.x, r.odometry.y, r.odometry.theta, r.room, r.command.left,
                r.command.right);
  out_ << buf;
  for (double v : r.senses.ir) out_ << ',' << static_cast<int>(v);
  for (double v : r.senses.light) out_ << ',' << static_cast<int>(v);
  out_ << ',' << (r.senses.object_present ? 1 : 0) << ',' << (r.senses.frame != nullptr ? 1 : 0) << '\n';
}

}  // namespace officebot::sim
