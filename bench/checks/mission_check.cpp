// The paper's mission metrics (eqs. 21–27) from the truth: balls collected and cleared; the
// route length s_p through the balls in the order they were really collected, cut into trips at
// the serves, each trip from and back to the clearing point; the mission time t from the start
// to the last ball cleared with serving excluded; T_limit = 2 s_p / v0 and success iff t <
// T_limit; SpeedRate = v̄ / v0 with v̄ the distance driven (outside serves) over t.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench/checks/mission_check.hpp"

#include "bench/checks/collected_route.hpp"
#include "bench/checks/metrics.hpp"
#include "common/error.hpp"

namespace hil::bench {
namespace {

class MissionCheck final : public Check {
 public:
  explicit MissionCheck(const MissionCheckDef& def) : def_(def) {
    r_.name = "mission";
    char b[200];
    std::snprintf(b, sizeof b, "collected %s, cleared %s%s, SpeedRate >= %.2f (v0 = %.2f m/s)",
                  def.collected < 0 ? "all" : std::to_string(def.collected).c_str(),
                  def.cleared < 0 ? "all" : std::to_string(def.cleared).c_str(), def.t_limit ? ", t < T_limit = 2 s_p / v0" : "",
                  def.min_speed_rate, def.v0);
    r_.budget = b;
  }

  void observe(const Observation& o) override { route_.observe(o); }

  CheckResult finish(SimTime end, bool) override {
    route_.finish();
    const int balls = route_.balls(), captured = route_.collected(), cleared = route_.cleared();
    const double s_p = route_.routeMetres(), driven = route_.drivenMetres();
    const double t = route_.movingTime().toSeconds();
    const double t_limit = 2.0 * s_p / def_.v0;
    const double mean_speed = t > 0.0 ? driven / t : 0.0;
    const double speed_rate = mean_speed / def_.v0;
    const int need_collected = def_.collected < 0 ? balls : def_.collected;
    const int need_cleared = def_.cleared < 0 ? balls : def_.cleared;
    if (captured < need_collected) fail(r_, end, std::to_string(captured) + " of " + std::to_string(need_collected) + " balls collected");
    if (cleared < need_cleared) fail(r_, end, std::to_string(cleared) + " of " + std::to_string(need_cleared) + " balls cleared");
    char b[200];
    if (def_.t_limit && balls > 0 && !(t < t_limit)) {
      std::snprintf(b, sizeof b, "t = %.1f s is not below T_limit = %.1f s (s_p = %.2f m)", t, t_limit, s_p);
      fail(r_, end, b);
    }
    if (balls > 0 && speed_rate < def_.min_speed_rate) {
      std::snprintf(b, sizeof b, "SpeedRate %.3f below %.3f", speed_rate, def_.min_speed_rate);
      fail(r_, end, b);
    }
    std::snprintf(b, sizeof b, "%d/%d collected, %d cleared; s_p %.2f m, t %.1f s, T_limit %.1f s, v_mean %.3f m/s, SpeedRate %.3f",
                  captured, balls, cleared, s_p, t, t_limit, mean_speed, speed_rate);
    r_.summary = b;
    r_.metrics = {{"balls", balls},
                  {"collected", captured},
                  {std::string(metric::kBallsCleared.name), cleared},
                  {"route_m", s_p},
                  {std::string(metric::kMissionTime.name), t},
                  {"t_limit_s", t_limit},
                  {"success", balls == 0 || t < t_limit},
                  {"mean_speed", mean_speed},
                  {std::string(metric::kSpeedRate.name), speed_rate},
                  {"driven_m", driven},
                  {"last_cleared_s", route_.lastCleared().toSeconds()}};
    return r_;
  }

 private:
  MissionCheckDef def_;
  CheckResult r_;
  CollectedRoute route_;
};

}  // namespace

void MissionCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(collected >= -1 && cleared >= -1, "collected", "must be >= 0, or -1 for all");
  v.check(v0 > 0.0, "v0", "must be > 0", v0);
  v.check(min_speed_rate >= 0.0, "min_speed_rate", "must be >= 0", min_speed_rate);
}

std::unique_ptr<Check> makeCheck(const MissionCheckDef& def, const CheckContext&) {
  return std::make_unique<MissionCheck>(def);
}

}  // namespace hil::bench
