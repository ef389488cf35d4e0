#pragma once
// Packs and unpacks the signals of one DBC message: physical values ↔ frame bytes, either byte
// order, signed or unsigned, integer or float, factor and offset, simple and extended multiplexing
// (a signal is present when its multiplexor is present and its raw value lies in the signal's
// ranges). Per-signal bit positions are worked out once, so a frame costs a few shifts and masks
// per signal. Bits of a signal that runs past the message's end (a tolerated DBC irregularity)
// read as 0 and are never written.

#include <cstdint>
#include <span>
#include <vector>

#include "firmware_iface/can_frame.hpp"
#include "firmware_iface/dbc.hpp"

namespace hil::fwif {

class SignalCodec {
 public:
  explicit SignalCodec(const Message& message);

  // Writes the frame for `physical` (one value per signal, in the message's order). A value
  // beyond what the signal can carry saturates; non-finite values encode as 0. Multiplexed
  // signals not selected by the multiplexor's value are left out. Returns how many saturated.
  int encode(std::span<const double> physical, CanFrame& out) const;
  // Reads every signal; multiplexed signals not present in this frame read NaN.
  void decode(const CanFrame& in, std::span<double> physical) const;
  // The raw (unscaled) value of one signal; std::out_of_range for a signal index it lacks.
  std::int64_t raw(const CanFrame& in, std::size_t signal) const;
  double physical(const CanFrame& in, std::size_t signal) const;

  const Message& message() const { return *message_; }
  std::size_t size() const { return layout_.size(); }

 private:
  struct Layout {
    int lsb;           // bit position of the least significant bit in the little-endian (Intel)
                       // or big-endian (Motorola) bit sequence of the payload
    int length;
    bool motorola;
    bool is_signed;
    ValueType type;
    double factor, offset;
    std::int64_t raw_min, raw_max;  // what the bits can hold
    int mux_source;                 // index of the multiplexor, -1 when always present
    std::vector<MuxRange> mux_ranges;  // raw values of that multiplexor that select this signal
    bool clipped;                   // runs past the message's end: bit by bit, within it
  };
  struct Words {  // the payload of a frame of up to 8 bytes, read both ways
    std::uint64_t le = 0, be = 0;
  };
  static Words words(const CanFrame& f);
  static std::uint64_t bitsOf(const Words& w, const Layout& l);
  std::uint64_t extract(const CanFrame& f, const Layout& l) const;
  std::int64_t signExtend(const Layout& l, std::uint64_t bits) const;
  void insert(CanFrame& f, const Layout& l, std::uint64_t bits) const;
  std::uint64_t toBits(const Layout& l, double physical, bool& saturated) const;
  static bool selects(const Layout& l, std::int64_t mux_raw);
  bool presentIn(const Words& w, const CanFrame& f, std::size_t signal) const;
  bool presentFor(std::span<const double> physical, std::size_t signal) const;
  double fromBits(const Layout& l, std::uint64_t bits) const;

  const Message* message_;
  std::vector<Layout> layout_;
};

}  // namespace hil::fwif
