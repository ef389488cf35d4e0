// The serve cycle, from the firmware's mechanism commands and the plant's truth: a serve starts
// only with balls stored (and a full track when required) and the robot within the clearing
// radius; it ends with the track empty and within its duration budget; the feed rod does not
// run on an empty storage for longer than its budget, nor into a serve wheel not yet at speed;
// every served ball lands in the clearing bin; the serve stops within its budget of the track
// emptying (the end laser's trigger: the arrival of the stopping MECH_CMD, in real time
// inconclusive where the bench itself was late meanwhile); collection resumes while balls remain.
#include <cmath>
#include <cstdio>

#include "bench/checks/serve_check.hpp"

#include "common/error.hpp"

namespace hil::bench {
namespace {

class ServeCheck final : public Check {
 public:
  explicit ServeCheck(const ServeCheckDef& def) : def_(def) {
    r_.name = "serve";
    char b[480];
    std::snprintf(b, sizeof b, "starts within %.2f m of the clearing point with balls stored%s; ends with the track empty within %.0f s, "
                  "%.1f s at most after it emptied; feed on an empty storage <= %.1f s, only into a wheel at %.0f %% of its speed; "
                  "at most %d balls missing the bin; collecting again within %.0f s while balls remain",
                  def.clearing_radius, def.require_full ? " and the track full" : "", def.max_duration.toSeconds(),
                  def.stop_within.toSeconds(), def.empty_running.toSeconds(), 100.0 * def.feed_wheel_fraction, def.max_missed,
                  def.resume_within.toSeconds());
    r_.budget = b;
  }

  void observe(const Observation& o) override {
    for (const DecodedFrame& d : o.from_firmware) {
      const auto mech = d.as<fwif::views::MechCmd>();
      if (!mech) continue;
      const bool brush = mech->brush, feed = mech->feed, wheel = mech->serve_wheel;
      feed_ = feed;
      if ((feed || wheel) && !serving_) start(o, d);
      else if (!feed && !wheel && serving_) stop(o, d);
      if (brush && awaiting_resume_) awaiting_resume_ = false;
    }
    for (const plant::PlantEvent& e : o.events) {
      if (e.kind != plant::EventKind::BallLanded) continue;
      if (++missed_ <= def_.max_missed) continue;
      char b[120];
      std::snprintf(b, sizeof b, "served ball %u landed outside the bin at (%.2f, %.2f), %.2f m from the clearing point",
                    static_cast<unsigned>(e.ball), e.where.x(), e.where.y(), e.where.norm());
      fail(r_, e.time, b);
    }
    const bool track_empty = o.truth.storage.in_track == 0 && o.truth.storage.in_channel == 0;
    if (!serving_ || !track_empty) emptied_at_.reset();
    else if (!emptied_at_) emptied_at_ = o.t;
    const plant::MechanismTruth& m = o.truth.mechanisms;
    if (m.feed) {
      slowest_feed_ = std::fmin(slowest_feed_, m.serve_wheel_fraction);
      if (m.serve_wheel_fraction < def_.feed_wheel_fraction && !flagged_slow_feed_) {
        flagged_slow_feed_ = true;
        char b[120];
        std::snprintf(b, sizeof b, "feed rod running with the serve wheel at %.0f %% of its speed", 100.0 * m.serve_wheel_fraction);
        fail(r_, o.t, b);
      }
    }
    if (serving_ && feed_ && o.truth.storage.aboard() == 0) {
      if (!empty_since_) empty_since_ = o.t;
      if (o.t - *empty_since_ > def_.empty_running && !flagged_empty_) {
        flagged_empty_ = true;
        fail(r_, o.t, "feed rod running on an empty storage for " + formatSeconds(o.t - *empty_since_));
      }
    } else {
      empty_since_.reset();
    }
    if (awaiting_resume_ && !o.truth.floor.empty() && o.t - stopped_at_ > def_.resume_within) {
      awaiting_resume_ = false;
      fail(r_, o.t, "no collecting within " + formatSeconds(def_.resume_within) + " of the serve that ended at " +
                        formatSeconds(stopped_at_) + " with " + std::to_string(o.truth.floor.size()) + " balls on the floor");
    }
  }

  CheckResult finish(SimTime end, bool) override {
    if (serving_ && end - started_at_ > def_.max_duration) fail(r_, end, "serve started at " + formatSeconds(started_at_) + " never ended");
    char b[300];
    std::snprintf(b, sizeof b, "%d serves, %.1f s serving in all, longest %.1f s, stopped %.2f s at most after the track emptied, "
                  "farthest start %.2f m from the clearing point, %d balls missed the bin",
                  serves_, total_.toSeconds(), longest_.toSeconds(), slowest_stop_.toSeconds(), farthest_, missed_);
    r_.summary = b;
    r_.metrics["serves"] = serves_;
    r_.metrics["serving_s"] = total_.toSeconds();
    r_.metrics["longest_serve_s"] = longest_.toSeconds();
    r_.metrics["farthest_start_m"] = farthest_;
    r_.metrics["stop_latency_s"] = slowest_stop_.toSeconds();
    r_.metrics["missed_bin"] = missed_;
    if (slowest_feed_ <= 1.0) r_.metrics["slowest_wheel_at_feed"] = slowest_feed_;
    return r_;
  }

 private:
  void start(const Observation& o, const DecodedFrame& d) {
    serving_ = true;
    flagged_empty_ = false;
    started_at_ = o.t;
    ++serves_;
    const double r = o.truth.chassis.pose.position.norm();
    farthest_ = std::fmax(farthest_, r);
    char b[160];
    if (r > def_.clearing_radius) {
      std::snprintf(b, sizeof b, "serve started %.2f m from the clearing point", r);
      fail(r_, o.t, b, d.frame);
    }
    const plant::StorageTruth& s = o.truth.storage;
    if (s.aboard() == 0) fail(r_, o.t, "serve started with nothing stored", d.frame);
    if (def_.require_full && s.in_track < s.track_capacity) {
      std::snprintf(b, sizeof b, "serve started with %d of %d balls in the track", s.in_track, s.track_capacity);
      fail(r_, o.t, b, d.frame);
    }
  }

  void stop(const Observation& o, const DecodedFrame& d) {
    serving_ = false;
    const SimTime took = o.t - started_at_;
    total_ += took;
    longest_ = std::max(longest_, took);
    if (took > def_.max_duration) fail(r_, o.t, "serve took " + formatSeconds(took), d.frame);
    if (emptied_at_) judgeStop(o, d, *emptied_at_);
    if (o.truth.storage.in_track > 0)
      fail(r_, o.t, "serve ended with " + std::to_string(o.truth.storage.in_track) + " balls in the track", d.frame);
    stopped_at_ = o.t;
    awaiting_resume_ = true;
  }

  // The stopping MECH_CMD arrived `d.at - emptied` after the track emptied: the firmware's, unless
  // the bench itself was late meanwhile (real time).
  void judgeStop(const Observation& o, const DecodedFrame& d, SimTime emptied) {
    const SimTime latency = d.at - emptied;
    slowest_stop_ = std::max(slowest_stop_, latency);
    if (latency <= def_.stop_within) return;
    failTiming(r_, o, emptied, d.at, "serve stopped " + formatSeconds(latency) + " after the track emptied at " + formatSeconds(emptied),
               d.frame);
  }

  ServeCheckDef def_;
  CheckResult r_;
  bool serving_ = false, feed_ = false, flagged_empty_ = false, awaiting_resume_ = false, flagged_slow_feed_ = false;
  double slowest_feed_ = 2.0;  // the serve wheel's lowest speed fraction seen with the feed rod running; > 1: never ran
  SimTime started_at_, stopped_at_, total_, longest_;
  std::optional<SimTime> empty_since_;
  std::optional<SimTime> emptied_at_;  // serving, the track (and the serve channel) empty since
  SimTime slowest_stop_;               // the longest track-emptied → serve-stopped
  int serves_ = 0, missed_ = 0;  // missed_: served balls that landed outside the bin
  double farthest_ = 0.0;
};

}  // namespace

void ServeCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(clearing_radius > 0.0, "clearing_radius", "must be > 0", clearing_radius);
  v.check(max_duration > SimTime::zero(), "max_duration", "must be > 0");
  v.check(empty_running >= SimTime::zero(), "empty_running", "must be >= 0");
  v.check(resume_within > SimTime::zero(), "resume_within", "must be > 0");
  v.check(max_missed >= 0, "max_missed", "must be >= 0", max_missed);
  v.check(stop_within > SimTime::zero(), "stop_within", "must be > 0");
  v.check(feed_wheel_fraction >= 0.0 && feed_wheel_fraction <= 1.0, "feed_wheel_fraction", "must be in 0..1", feed_wheel_fraction);
}

std::unique_ptr<Check> makeCheck(const ServeCheckDef& def, const CheckContext&) {
  return std::make_unique<ServeCheck>(def);
}

}  // namespace hil::bench
