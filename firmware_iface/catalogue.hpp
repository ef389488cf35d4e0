#pragma once
// A firmware's message catalogue bound to the bench: its DBC plus a signal map. Turns a group
// of bench values into its frame and a received frame back into its group, applying the map's
// unit conversions; everything is resolved once, at construction.

#include <cstdint>
#include <optional>
#include <vector>

#include "firmware_iface/bench_signals.hpp"
#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/dbc.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/signal_codec.hpp"
#include "firmware_iface/signal_map.hpp"

namespace hil::fwif {

enum class DecodeStatus : std::uint8_t { Ok, UnknownId, WrongLength, WrongKind };

inline constexpr std::size_t kMaxMessageSignals = 64;  // signals in a message the bench binds

class Catalogue {
 public:
  // Throws ConfigError when the map names messages or signals the DBC lacks, splits a group over
  // several messages, binds one message to two groups, or needs a unit conversion hilbench does
  // not know; or when the firmware's wheel command is not bound.
  Catalogue(Dbc dbc, const SignalMap& map);
  Catalogue(Catalogue&&) = default;
  Catalogue& operator=(Catalogue&&) = default;
  // hilbench's own catalogue: the built-in robot.dbc with the default map.
  static Catalogue robot();

  bool carries(Group g) const { return bound_[static_cast<std::size_t>(g)].has_value(); }
  // The frame carrying `values` (in the group's order); false when the group is not bound.
  bool encode(Group g, const GroupValues& values, CanFrame& out) const;
  DecodeStatus decode(const CanFrame& frame, Group& group, GroupValues& values) const;

  const Dbc& dbc() const { return *dbc_; }
  const Message* messageOf(Group g) const;
  // The DBC signal bound to slot `slot` of group g, or nullptr.
  const Signal* signalOf(Group g, std::size_t slot) const;

 private:
  struct Slot {
    int dbc_signal = -1;  // index in the message; -1: not bound
    double scale = 1.0, offset = 0.0;
  };
  struct Bound {
    std::size_t message;
    std::array<Slot, kMaxGroupSignals> slots;
    std::vector<double> defaults;  // physical values of unbound signals (raw 0)
  };
  void bind(Group g, const SignalMap& map);

  std::unique_ptr<Dbc> dbc_;  // stable address: codecs point into it
  std::vector<SignalCodec> codecs_;  // one per DBC message
  std::array<std::optional<Bound>, kGroupCount> bound_;
  std::vector<std::pair<std::uint32_t, Group>> by_id_;  // (id | extended flag) → group, sorted
};

}  // namespace hil::fwif
