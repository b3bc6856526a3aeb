#include "fourws/eval/run_csv.hpp"

#include <cmath>
#include <sstream>

namespace fourws::eval {

std::string formatRadius(double R) {
  if (std::isinf(R)) return "inf";
  std::ostringstream os;
  os.precision(12);
  os << R;
  return os.str();
}

namespace {

constexpr const char* kStateColumns =
    "t,x,y,yaw,vx,vy,omega,slip,cross_track,heading_error,delta1,delta2,delta3,delta4,V1,V2,"
    "V3,V4";

void writeState(std::ostream& f, double t, const Pose2& p, const Twist& tw, double slip,
                double cross_track, double heading_error, const PerWheel<double>& delta,
                const PerWheel<double>& V) {
  f << t << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << tw.vx << ',' << tw.vy << ','
    << tw.omega << ',' << slip << ',' << cross_track << ',' << heading_error;
  for (double d : delta) f << ',' << d;
  for (double v : V) f << ',' << v;
}

}  // namespace

void writeTrajectoryCsv(std::ostream& f, const TrackingRun& run) {
  const auto old_precision = f.precision(12);
  f << kStateColumns
    << ",slip_speed1,slip_speed2,slip_speed3,slip_speed4,slip_angle1,slip_angle2,slip_angle3,"
       "slip_angle4,utilization1,utilization2,utilization3,utilization4\n";
  for (const auto& s : run.samples) {
    writeState(f, s.t, s.pose, s.twist, s.slip, s.cross_track, s.heading_error, s.delta, s.V);
    for (const auto& c : s.contact) f << ',' << c.slip_speed;
    for (const auto& c : s.contact) f << ',' << c.slip_angle;
    for (const auto& c : s.contact) f << ',' << c.utilization;
    f << '\n';
  }
  f.precision(old_precision);
}

void writeMeasurementsCsv(std::ostream& f, const TrackingRun& run) {
  const auto old_precision = f.precision(12);
  f << kStateColumns << ",delta_rate1,delta_rate2,delta_rate3,delta_rate4,pose_age"
    << ",drive_torque1,drive_torque2,drive_torque3,drive_torque4\n";
  for (const auto& s : run.samples) {
    const auto& m = s.measured;
    writeState(f, s.t, m.pose, s.measured_twist, s.measured_slip, s.measured_cross_track,
               s.measured_heading_error, m.delta, m.V);
    for (double r : m.delta_rate) f << ',' << r;
    f << ',' << m.pose_age;
    for (double q : m.drive_torque) f << ',' << q;
    f << '\n';
  }
  f.precision(old_precision);
}

void writeCommandsCsv(std::ostream& f, const TrackingRun& run) {
  const auto old_precision = f.precision(12);
  f << "t,R,beta,d,delta1,delta2,delta3,delta4,V1,V2,V3,V4,mode,result,solve_us,iterations\n";
  for (const auto& s : run.samples) {
    const auto& o = s.output;
    f << s.t << ',' << formatRadius(o.icr.R()) << ',' << o.icr.beta() << ','
      << static_cast<int>(o.icr.direction());
    for (double d : o.commands.delta) f << ',' << d;
    for (double v : o.commands.V) f << ',' << v;
    f << ',' << (o.mode == tracking::TrackerMode::Tracking ? "tracking" : "resteering") << ','
      << tracking::toString(s.result) << ',' << s.solve_seconds * 1e6 << ',' << o.iterations
      << '\n';
  }
  f.precision(old_precision);
}

}  // namespace fourws::eval
