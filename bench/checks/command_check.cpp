// Command validity: every wheel target finite and within the motors' speed, and the forward
// and angular acceleration implied by successive commands (at their arrival times, at least a
// DBC cycle apart) within their budgets.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/checks/command_check.hpp"

#include "common/error.hpp"
#include "firmware_iface/catalogue.hpp"
#include "common/units.hpp"
#include "plant/plant_def.hpp"

namespace hil::bench {
namespace {

class CommandCheck final : public Check {
 public:
  CommandCheck(const CommandCheckDef& def, const plant::PlantDef& plant, const fwif::Catalogue& catalogue)
      : def_(def), rpm_to_ms_(2.0 * kPi / 60.0 * plant.chassis.wheel_radius), track_(plant.chassis.track_width) {
    if (const fwif::Message* m = catalogue.messageOf(fwif::Group::WheelCmd)) cycle_ = SimTime::ms(std::max(0, catalogue.dbc().cycleTimeMs(*m)));
    r_.name = "commands";
    char b[160];
    std::snprintf(b, sizeof b, "wheel targets finite, |rpm| <= %.1f, forward acceleration <= %.2f m/s^2, angular <= %.2f rad/s^2",
                  def.max_rpm, def.max_accel, def.max_yaw_accel);
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    for (const DecodedFrame& d : o.from_firmware) {
      const auto cmd = d.as<fwif::views::WheelCmd>();
      if (!cmd) continue;
      const double l = cmd->left_rpm, r = cmd->right_rpm;
      ++count_;
      char b[128];
      if (!std::isfinite(l) || !std::isfinite(r)) {
        fail(r_, o.t, "wheel target not finite", d.frame);
        continue;
      }
      peak_rpm_ = std::fmax(peak_rpm_, std::fmax(std::fabs(l), std::fabs(r)));
      if (std::fabs(l) > def_.max_rpm || std::fabs(r) > def_.max_rpm) {
        std::snprintf(b, sizeof b, "wheel target %.1f / %.1f rpm beyond %.1f", l, r, def_.max_rpm);
        fail(r_, o.t, b, d.frame);
      }
      const double v = 0.5 * (l + r) * rpm_to_ms_, omega = (r - l) * rpm_to_ms_ / track_;
      if (have_last_ && d.at > last_t_) {
        // At least the DBC cycle: on a real link arrival jitter would read as acceleration (the
        // cycles check judges the timing).
        const double dt = std::max(d.at - last_t_, cycle_).toSeconds();
        const double accel = std::fabs(v - last_v_) / dt, yaw_accel = std::fabs(omega - last_omega_) / dt;
        peak_accel_ = std::fmax(peak_accel_, accel);
        peak_yaw_accel_ = std::fmax(peak_yaw_accel_, yaw_accel);
        if (accel > def_.max_accel) {
          std::snprintf(b, sizeof b, "forward acceleration %.2f m/s^2 (v %.3f -> %.3f m/s)", accel, last_v_, v);
          fail(r_, o.t, b, d.frame);
        }
        if (yaw_accel > def_.max_yaw_accel) {
          std::snprintf(b, sizeof b, "angular acceleration %.2f rad/s^2 (omega %.3f -> %.3f rad/s)", yaw_accel, last_omega_, omega);
          fail(r_, o.t, b, d.frame);
        }
      }
      have_last_ = true;
      last_v_ = v;
      last_omega_ = omega;
      last_t_ = d.at;
    }
  }

  CheckResult finish(SimTime, bool) override {
    if (count_ == 0) fail(r_, SimTime::zero(), "no wheel command at all");
    char b[200];
    std::snprintf(b, sizeof b, "%llu commands, peak %.1f rpm, peak forward acceleration %.2f m/s^2, peak angular acceleration %.2f rad/s^2",
                  static_cast<unsigned long long>(count_), peak_rpm_, peak_accel_, peak_yaw_accel_);
    r_.summary = b;
    r_.metrics["wheel_commands"] = static_cast<double>(count_);
    r_.metrics["peak_rpm"] = peak_rpm_;
    r_.metrics["peak_accel"] = peak_accel_;
    r_.metrics["peak_yaw_accel"] = peak_yaw_accel_;
    return r_;
  }

 private:
  CommandCheckDef def_;
  double rpm_to_ms_, track_;
  CheckResult r_;
  std::uint64_t count_ = 0;
  bool have_last_ = false;
  SimTime cycle_;  // WHEEL_CMD's GenMsgCycleTime (0: none)
  double last_v_ = 0.0, last_omega_ = 0.0, peak_rpm_ = 0.0, peak_accel_ = 0.0, peak_yaw_accel_ = 0.0;
  SimTime last_t_;
};

}  // namespace

void CommandCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_rpm > 0.0, "max_rpm", "must be > 0", max_rpm);
  v.check(max_accel > 0.0, "max_accel", "must be > 0", max_accel);
  v.check(max_yaw_accel > 0.0, "max_yaw_accel", "must be > 0", max_yaw_accel);
}

std::unique_ptr<Check> makeCheck(const CommandCheckDef& def, const CheckContext& context) {
  return std::make_unique<CommandCheck>(def, context.plant, context.catalogue);
}

}  // namespace hil::bench
