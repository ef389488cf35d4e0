#include "firmware_iface/signal_codec.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace hil::fwif {

static std::uint64_t maskOf(int length) { return length >= 64 ? ~0ULL : (1ULL << length) - 1; }

SignalCodec::SignalCodec(const Message& message) : message_(&message) {
  const Signal* mux = message.multiplexor();
  const int mux_index = mux != nullptr ? message.signalIndex(mux->name) : -1;
  for (const Signal& s : message.signals) {
    Layout l{};
    l.length = s.length;
    l.motorola = s.order == ByteOrder::Motorola;
    // Motorola: sequential big-endian index of the MSB, then of the LSB len-1 bits later.
    l.lsb = l.motorola ? (s.start_bit / 8) * 8 + (7 - s.start_bit % 8) + s.length - 1 : s.start_bit;
    l.is_signed = s.is_signed;
    l.type = s.type;
    l.factor = s.factor;
    l.offset = s.offset;
    if (s.is_signed) {
      l.raw_min = s.length >= 64 ? std::numeric_limits<std::int64_t>::min() : -(std::int64_t{1} << (s.length - 1));
      l.raw_max = s.length >= 64 ? std::numeric_limits<std::int64_t>::max() : (std::int64_t{1} << (s.length - 1)) - 1;
    } else {
      l.raw_min = 0;
      l.raw_max = s.length >= 63 ? std::numeric_limits<std::int64_t>::max() : (std::int64_t{1} << s.length) - 1;
    }
    // Extended multiplexing names the multiplexor; simple multiplexing means the message's "M".
    l.mux_source = !s.mux_switch.empty() ? message.signalIndex(s.mux_switch) : s.mux_value ? mux_index : -1;
    if (!s.mux_ranges.empty()) l.mux_ranges = s.mux_ranges;
    else if (s.mux_value) l.mux_ranges = {MuxRange{*s.mux_value, *s.mux_value}};
    const int last = l.motorola ? l.lsb : l.lsb + l.length - 1;
    l.clipped = last >= 8 * message.dlc;
    layout_.push_back(std::move(l));
  }
}

// Bit b of the payload: Intel counts b = 8·byte + bit; Motorola counts b = 8·byte + (7 − bit).
static int bitAt(const CanFrame& f, int b, bool motorola) {
  const int byte = b / 8, bit = motorola ? 7 - b % 8 : b % 8;
  return (f.data[static_cast<std::size_t>(byte)] >> bit) & 1;
}

SignalCodec::Words SignalCodec::words(const CanFrame& f) {
  Words w;
  for (std::size_t i = 0; i < 8 && i < f.len; ++i) {
    w.le |= static_cast<std::uint64_t>(f.data[i]) << (8 * i);
    w.be |= static_cast<std::uint64_t>(f.data[i]) << (56 - 8 * i);
  }
  return w;
}

std::uint64_t SignalCodec::bitsOf(const Words& w, const Layout& l) {
  return (l.motorola ? w.be >> (63 - l.lsb) : w.le >> l.lsb) & maskOf(l.length);
}

std::uint64_t SignalCodec::extract(const CanFrame& f, const Layout& l) const {
  if (message_->dlc <= 8 && !l.clipped) return bitsOf(words(f), l);  // fast path: the payload as a 64-bit word
  std::uint64_t v = 0;
  const int bytes = std::min<int>(f.len, message_->dlc);
  for (int k = 0; k < l.length; ++k) {  // k-th bit from the least significant
    const int b = l.motorola ? l.lsb - k : l.lsb + k;
    if (b / 8 < bytes) v |= static_cast<std::uint64_t>(bitAt(f, b, l.motorola)) << k;
  }
  return v;
}

std::int64_t SignalCodec::signExtend(const Layout& l, std::uint64_t bits) const {
  if (l.is_signed && l.length < 64 && ((bits >> (l.length - 1)) & 1u))
    return static_cast<std::int64_t>(bits | ~maskOf(l.length));
  return static_cast<std::int64_t>(bits);
}

void SignalCodec::insert(CanFrame& f, const Layout& l, std::uint64_t bits) const {
  for (int k = 0; k < l.length; ++k) {
    const int b = l.motorola ? l.lsb - k : l.lsb + k;
    const int byte = b / 8, bit = l.motorola ? 7 - b % 8 : b % 8;
    if (byte >= message_->dlc) continue;  // past the message's end: never sent
    auto& d = f.data[static_cast<std::size_t>(byte)];
    d = static_cast<std::uint8_t>((d & ~(1u << bit)) | (((bits >> k) & 1u) << bit));
  }
}

std::uint64_t SignalCodec::toBits(const Layout& l, double physical, bool& saturated) const {
  const double scaled = std::isfinite(physical) ? (physical - l.offset) / l.factor : 0.0;
  if (l.type == ValueType::Float32) return std::bit_cast<std::uint32_t>(static_cast<float>(scaled));
  if (l.type == ValueType::Float64) return std::bit_cast<std::uint64_t>(scaled);
  const double rounded = std::round(scaled);
  std::int64_t raw;
  if (rounded <= static_cast<double>(l.raw_min)) {
    raw = l.raw_min;
    saturated = rounded < static_cast<double>(l.raw_min);
  } else if (rounded >= static_cast<double>(l.raw_max)) {
    raw = l.raw_max;
    saturated = rounded > static_cast<double>(l.raw_max);
  } else {
    raw = static_cast<std::int64_t>(rounded);
  }
  return static_cast<std::uint64_t>(raw) & maskOf(l.length);
}

double SignalCodec::fromBits(const Layout& l, std::uint64_t bits) const {
  if (l.type == ValueType::Float32)
    return static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits))) * l.factor + l.offset;
  if (l.type == ValueType::Float64) return std::bit_cast<double>(bits) * l.factor + l.offset;
  if (!l.is_signed) return static_cast<double>(bits) * l.factor + l.offset;  // all 64 bits may be set
  return static_cast<double>(signExtend(l, bits)) * l.factor + l.offset;
}

int SignalCodec::encode(std::span<const double> physical, CanFrame& out) const {
  out = CanFrame{};
  out.id = message_->id;
  out.extended = message_->extended;
  out.len = static_cast<std::uint8_t>(message_->dlc);
  out.fd = message_->dlc > 8;
  int saturated = 0;
  std::uint64_t le = 0, be = 0;
  for (std::size_t i = 0; i < layout_.size() && i < physical.size(); ++i) {
    const Layout& l = layout_[i];
    if (!presentFor(physical, i)) continue;
    bool sat = false;
    const std::uint64_t bits = toBits(l, physical[i], sat);
    saturated += sat;
    if (message_->dlc > 8 || l.clipped) {
      insert(out, l, bits);
    } else if (l.motorola) {
      be |= bits << (63 - l.lsb);
    } else {
      le |= bits << l.lsb;
    }
  }
  if (message_->dlc <= 8)
    for (std::size_t i = 0; i < 8; ++i)
      out.data[i] |= static_cast<std::uint8_t>((le >> (8 * i)) | (be >> (56 - 8 * i)));
  return saturated;
}

bool SignalCodec::selects(const Layout& l, std::int64_t mux_raw) {
  for (const MuxRange& r : l.mux_ranges)
    if (mux_raw >= r.lo && mux_raw <= r.hi) return true;
  return false;
}

// Present when every multiplexor up the chain is present and selects the one below it (the
// reader rejects cycles). `w` is `f` read as words, for the fast path.
bool SignalCodec::presentIn(const Words& w, const CanFrame& f, std::size_t signal) const {
  const Layout& l = layout_[signal];
  if (l.mux_source < 0) return true;
  const auto m = static_cast<std::size_t>(l.mux_source);
  const Layout& ml = layout_[m];
  const std::uint64_t bits = message_->dlc <= 8 && !ml.clipped ? bitsOf(w, ml) : extract(f, ml);
  return selects(l, signExtend(ml, bits)) && presentIn(w, f, m);
}

// The same on the values to encode: a multiplexor's value is compared by its raw value.
bool SignalCodec::presentFor(std::span<const double> physical, std::size_t signal) const {
  const Layout& l = layout_[signal];
  if (l.mux_source < 0) return true;
  const auto m = static_cast<std::size_t>(l.mux_source);
  if (m >= physical.size()) return false;
  const Layout& ml = layout_[m];
  return selects(l, std::llround((physical[m] - ml.offset) / ml.factor)) && presentFor(physical, m);
}

std::int64_t SignalCodec::raw(const CanFrame& in, std::size_t signal) const {
  const Layout& l = layout_.at(signal);
  return signExtend(l, extract(in, l));
}

double SignalCodec::physical(const CanFrame& in, std::size_t signal) const {
  const Layout& l = layout_.at(signal);
  if (!presentIn(words(in), in, signal)) return std::numeric_limits<double>::quiet_NaN();
  return fromBits(l, extract(in, l));
}

void SignalCodec::decode(const CanFrame& in, std::span<double> out) const {
  if (message_->dlc > 8) {
    for (std::size_t i = 0; i < layout_.size() && i < out.size(); ++i) out[i] = physical(in, i);
    return;
  }
  const Words w = words(in);  // read the payload once for all signals
  for (std::size_t i = 0; i < layout_.size() && i < out.size(); ++i) {
    const Layout& l = layout_[i];
    if (l.mux_source >= 0 && !presentIn(w, in, i)) {
      out[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    out[i] = fromBits(l, l.clipped ? extract(in, l) : bitsOf(w, l));
  }
}

}  // namespace hil::fwif
