// Protocol: the firmware's frames must all be frames of its catalogue (known id, right length),
// and what it sends must be frames at all (the link's protocol errors: a datagram of no CAN
// frame's size, a malformed SLCAN line or binary frame).
// A firmware that also sends well-formed commands is not excused its malformed ones. The summary
// also says how the inputs were delivered (exact or latched, stop by stop), since the timing
// the other checks judge depends on it.
#include <cstdio>

#include "bench/checks/protocol_check.hpp"

#include "common/error.hpp"

namespace hil::bench {
namespace {

class ProtocolCheck final : public Check {
 public:
  explicit ProtocolCheck(const ProtocolCheckDef& def) : def_(def) {
    r_.name = "protocol";
    r_.budget = "firmware frames the catalogue cannot decode, and garbage on the link, <= " + std::to_string(def.max_bad_frames);
  }

  void observe(const Observation& o) override {
    ++(o.latched ? latched_ : exact_);
    for (const fwif::CanFrame* f : o.undecodable) {
      ++bad_;
      if (bad_ > def_.max_bad_frames) fail(r_, o.t, "a frame the catalogue cannot decode (unknown id or wrong length)", f);
    }
    if (o.link_errors > link_errors_) {
      bad_ += static_cast<int>(o.link_errors - link_errors_);
      if (bad_ > def_.max_bad_frames)
        fail(r_, o.t, std::to_string(o.link_errors - link_errors_) + " protocol errors on the link (bytes or datagrams that were no frame)");
      link_errors_ = o.link_errors;
    }
  }

  CheckResult finish(SimTime, bool) override {
    r_.summary = std::to_string(bad_) + " undecodable firmware frames (" + std::to_string(link_errors_) + " of them garbage on the link); " +
                 delivery();
    r_.metrics["bad_frames"] = bad_;
    r_.metrics["link_errors"] = static_cast<double>(link_errors_);
    r_.metrics["latched_stops"] = static_cast<double>(latched_);
    r_.metrics["exact_stops"] = static_cast<double>(exact_);
    return r_;
  }

 private:
  ProtocolCheckDef def_;
  CheckResult r_;
  int bad_ = 0;
  std::uint64_t link_errors_ = 0;  // the link's protocol errors seen so far
  std::uint64_t latched_ = 0, exact_ = 0;  // stops by the delivery of their inputs

  std::string delivery() const {
    if (latched_ == 0) return "inputs delivered exact (each at its publish time) at all " + std::to_string(exact_) + " stops";
    if (exact_ == 0) return "inputs latched to the firmware's wake-ups at all " + std::to_string(latched_) + " stops";
    return "inputs latched at " + std::to_string(latched_) + " stops, exact at " + std::to_string(exact_) +
           " (before the firmware declared latched)";
  }
};

}  // namespace

void ProtocolCheckDef::validate(const std::string& at) const {
  const Validator v(at);
  v.check(max_bad_frames >= 0, "max_bad_frames", "must be >= 0", max_bad_frames);
}

std::unique_ptr<Check> makeCheck(const ProtocolCheckDef& def, const CheckContext&) {
  return std::make_unique<ProtocolCheck>(def);
}

}  // namespace hil::bench
