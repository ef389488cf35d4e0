#include "bench/truth_log.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "common/error.hpp"

namespace hil::bench {
namespace {

static_assert(std::endian::native == std::endian::little, "truth.bin is written in the host's byte order: little-endian");

constexpr char kMagic[8] = {'H', 'I', 'L', 'T', 'R', 'U', 'T', 'H'};
constexpr char kStopTag = 'S', kEndTag = 'E';
constexpr std::uint32_t kMaxList = 1u << 20;  // more elements than this is a corrupt file, not a run

// Appends fields to a byte string.
class Out {
 public:
  explicit Out(std::string& bytes) : b_(bytes) {}
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    b_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void time(const SimTime& t) { raw(t.count()); }
  void text(const std::string& s) {
    raw(static_cast<std::uint32_t>(s.size()));
    b_ += s;
  }
  template <class V, class Each>
  void list(const V& v, Each each) {
    raw(static_cast<std::uint32_t>(v.size()));
    for (const auto& e : v) each(*this, e);
  }

 private:
  std::string& b_;
};

// Reads fields back; a read past the end or a list too long to be real names the byte.
class In {
 public:
  In(const std::string& bytes, std::size_t& at, const std::string& path) : b_(bytes), at_(at), path_(path) {}
  template <class T>
  void raw(T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    need(sizeof v, "truncated record");
    if constexpr (std::is_same_v<T, bool>) {
      v = b_[at_] != 0;  // any other byte would make a bool with no value
    } else {
      std::memcpy(&v, b_.data() + at_, sizeof v);
    }
    at_ += sizeof v;
  }
  void time(SimTime& t) {
    std::int64_t us = 0;
    raw(us);
    t = SimTime::us(us);
  }
  void text(std::string& s) {
    std::uint32_t n = 0;
    raw(n);
    need(n, "truncated text");
    s.assign(b_, at_, n);
    at_ += n;
  }
  template <class V, class Each>
  void list(V& v, Each each) {
    std::uint32_t n = 0;
    raw(n);
    if (n > kMaxList) fail("a list of " + std::to_string(n) + " elements: not a truth log");
    v.resize(n);
    for (auto& e : v) each(*this, e);
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw ConfigError(path_, "byte " + std::to_string(at_) + ": " + why);
  }

 private:
  void need(std::size_t n, const char* why) const {
    if (b_.size() - at_ < n) fail(why);
  }
  const std::string& b_;
  std::size_t& at_;
  const std::string& path_;
};

// One value: T is const when writing. Every field of the truth below goes through here.
template <class A, class T>
void io(A& a, T& v) {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_same_v<U, SimTime>) a.time(v);
  else if constexpr (std::is_same_v<U, Eigen::Vector2d>) {
    a.raw(v[0]);
    a.raw(v[1]);
  } else if constexpr (std::is_same_v<U, Pose2>) {
    io(a, v.position);
    io(a, v.heading);
  } else if constexpr (std::is_same_v<U, plant::ContactTarget>) {
    io(a, v.kind);
    io(a, v.index);
  } else {
    a.raw(v);
  }
}

template <class A, class... T>
void ios(A& a, T&... v) {
  (io(a, v), ...);
}

// The truth's groups: each is repeated in a stop only when its bytes changed.
enum TruthGroup : unsigned { kClock, kChassis, kWheels, kStorage, kMechanisms, kFloor, kFlying, kContacts, kGroupCount };
static_assert(kGroupCount <= 8, "the group mask is one byte");

template <class A, class T>
void group(A& a, T& t, unsigned g) {
  switch (g) {
    case kClock: ios(a, t.time, t.step); break;
    case kChassis: {
      auto& c = t.chassis;
      ios(a, c.pose, c.velocity, c.velocity_body, c.yaw_rate, c.accel, c.accel_body, c.yaw_accel);
      break;
    }
    case kWheels:
      for (auto& w : t.wheels) ios(a, w.angle, w.speed, w.target, w.ground_speed, w.slipping);
      io(a, t.wheel_command_timed_out);
      break;
    case kStorage: {
      auto& s = t.storage;
      ios(a, s.in_collector, s.in_turntable, s.in_track, s.in_channel, s.track_capacity, s.track_length, s.start_distance,
          s.end_distance, s.collector_blocked, t.captured, t.cleared);
      break;
    }
    case kMechanisms: {
      auto& m = t.mechanisms;
      ios(a, m.brush, m.turntable, m.feed, m.serve_wheel, m.serve_wheel_fraction);
      break;
    }
    case kFloor: a.list(t.floor, [](A& x, auto& b) { ios(x, b.id, b.position, b.velocity); }); break;
    case kFlying: a.list(t.flying, [](A& x, auto& b) { ios(x, b.id, b.launched, b.lands, b.from, b.to); }); break;
    case kContacts: a.list(t.chassis_contacts, [](A& x, auto& c) { io(x, c); }); break;
    default: break;
  }
}

template <class A, class V>
void events(A& a, V& v) {
  a.list(v, [](A& x, auto& e) { ios(x, e.time, e.kind, e.ball, e.target, e.where, e.speed); });
}

template <class A, class T>
void allGroups(A& a, T& truth) {
  for (unsigned g = 0; g < kGroupCount; ++g) group(a, truth, g);
}

template <class A, class E>
void endRecord(A& a, E& e) {
  ios(a, e.end, e.reached, e.firmware_failed, e.verdict);
  a.text(e.reason);
  allGroups(a, e.truth);
  a.list(e.fault_windows, [](A& x, auto& w) {
    x.text(w.fault);
    ios(x, w.opened, w.closed);
  });
  a.list(e.late, [](A& x, auto& s) { ios(x, s.from, s.to, s.worst); });
}

}  // namespace

TruthLogWriter::TruthLogWriter(const std::filesystem::path& path)
    : file_(std::fopen(path.c_str(), "wb")), last_(kGroupCount) {
  if (!file_) throw std::runtime_error(path.string() + ": cannot create");
  Out(record_).raw(kTruthLogVersion);
  ok_ = std::fwrite(kMagic, 1, sizeof kMagic, file_.get()) == sizeof kMagic &&
        std::fwrite(record_.data(), 1, record_.size(), file_.get()) == record_.size();
}

TruthLogWriter::~TruthLogWriter() = default;

void TruthLogWriter::observe(const Observation& o) {
  record_.clear();
  Out r(record_);
  r.raw(kStopTag);
  const auto to = static_cast<std::uint32_t>(o.to_firmware.size()), from = static_cast<std::uint32_t>(o.received.size());
  ios(r, o.t, o.wakeup, o.latched, to, from, o.link_errors);
  const std::size_t mask_at = record_.size();
  std::uint8_t mask = 0;
  r.raw(mask);
  for (unsigned g = 0; g < kGroupCount; ++g) {
    group_.clear();
    Out gb(group_);
    group(gb, o.truth, g);
    if (g != kClock && group_ == last_[g]) continue;
    mask = static_cast<std::uint8_t>(mask | 1u << g);
    record_ += group_;
    last_[g].swap(group_);
  }
  record_[mask_at] = static_cast<char>(mask);
  events(r, o.events);
  ok_ = ok_ && std::fwrite(record_.data(), 1, record_.size(), file_.get()) == record_.size();
}

bool TruthLogWriter::finish(const RecordedEnd& end) {
  if (!file_) return false;
  record_.clear();
  Out r(record_);
  r.raw(kEndTag);
  endRecord(r, end);
  ok_ = ok_ && std::fwrite(record_.data(), 1, record_.size(), file_.get()) == record_.size();
  ok_ = std::fclose(file_.release()) == 0 && ok_;
  return ok_;
}

TruthLogReader::TruthLogReader(const std::filesystem::path& path) : path_(path.string()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path_, "cannot read");
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (bytes_.size() < sizeof kMagic || bytes_.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw ConfigError(path_, "not a truth log (no HILTRUTH header)");
  at_ = sizeof kMagic;
  std::uint32_t version = 0;
  In(bytes_, at_, path_).raw(version);
  if (version != kTruthLogVersion)
    throw ConfigError(path_, "truth log version " + std::to_string(version) + "; this hilbench reads version " +
                                 std::to_string(kTruthLogVersion));
  first_ = at_;
}

void TruthLogReader::rewind() {
  at_ = first_;
  truth_ = plant::Truth{};
}

bool TruthLogReader::next(RecordedStop& stop) {
  In in(bytes_, at_, path_);
  if (at_ == bytes_.size()) in.fail("no end record: the run did not finish writing it");
  char tag = 0;
  in.raw(tag);
  if (tag == kEndTag) {
    endRecord(in, end_);
    if (end_.verdict > Verdict::Inconclusive) in.fail("unknown verdict " + std::to_string(static_cast<int>(end_.verdict)));
    if (at_ != bytes_.size()) in.fail("bytes after the end record");
    return false;
  }
  if (tag != kStopTag) in.fail("unknown record tag " + std::to_string(static_cast<int>(tag)));
  std::uint8_t mask = 0;
  ios(in, stop.t, stop.wakeup, stop.latched, stop.to_firmware, stop.from_firmware, stop.link_errors, mask);
  for (unsigned g = 0; g < kGroupCount; ++g)
    if (mask & 1u << g) group(in, truth_, g);
  stop.truth = truth_;
  events(in, stop.events);
  for (const plant::PlantEvent& e : stop.events)  // an enum's byte out of its range is a corrupt file
    if (e.kind > plant::EventKind::WheelCommandTimeout || e.target.kind > plant::ContactTarget::Kind::Obstacle)
      in.fail("an event of unknown kind");
  return true;
}

}  // namespace hil::bench
