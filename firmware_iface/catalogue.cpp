#include "firmware_iface/catalogue.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif {

static std::uint32_t key(std::uint32_t id, bool extended) { return id | (extended ? 0x80000000u : 0u); }

Catalogue::Catalogue(Dbc dbc, const SignalMap& map) : dbc_(std::make_unique<Dbc>(std::move(dbc))) {
  codecs_.reserve(dbc_->messages.size());
  for (const Message& m : dbc_->messages) codecs_.emplace_back(m);
  for (const GroupInfo& g : groups()) bind(g.group, map);
  if (!carries(Group::WheelCmd))
    throw ConfigError("signals.wheel_cmd", "the firmware's wheel command must be bound: the bench cannot drive without it");
  std::sort(by_id_.begin(), by_id_.end());
  for (std::size_t i = 1; i < by_id_.size(); ++i)
    if (by_id_[i].first == by_id_[i - 1].first)
      throw ConfigError(std::string("signals.") + std::string(info(by_id_[i].second).name),
                        "its message also carries " + std::string(info(by_id_[i - 1].second).name) +
                            "; each group needs a message of its own");
}

Catalogue Catalogue::robot() { return Catalogue(parseDbc(robotDbcText(), "robot.dbc"), SignalMap::robotDefault()); }

void Catalogue::bind(Group g, const SignalMap& map) {
  const GroupInfo& gi = info(g);
  Bound b{};
  const Message* msg = nullptr;
  for (std::size_t i = 0; i < gi.signals.size(); ++i) {
    const BenchSignal& bs = gi.signals[i];
    const auto it = map.bindings.find(std::string(bs.name));
    if (it == map.bindings.end()) continue;
    const SignalBinding& sb = it->second;
    const std::string key_path = "signals." + std::string(bs.name);
    const Message* m = dbc_->find(sb.message);
    if (m == nullptr) throw ConfigError(sb.where + ": " + key_path, "the DBC has no message " + sb.message);
    if (msg != nullptr && m != msg)
      throw ConfigError(sb.where + ": " + key_path, "group " + std::string(gi.name) + " is already bound to " +
                                                        msg->name + "; a group maps onto one message");
    msg = m;
    const int si = m->signalIndex(sb.signal);
    if (si < 0) throw ConfigError(sb.where + ": " + key_path, "message " + m->name + " has no signal " + sb.signal);
    double scale = sb.scale;
    const std::string dbc_unit = sb.unit.value_or(m->signals[static_cast<std::size_t>(si)].unit);
    // Dimensionless on either side ("") converts as is; two named units must be a known pair,
    // unless the map says how with an explicit scale.
    if (!bs.unit.empty() && !dbc_unit.empty()) {
      const auto f = unitFactor(bs.unit, dbc_unit);
      if (f) scale *= *f;
      else if (sb.unit || !sb.explicit_scale)
        throw ConfigError(sb.where + ": " + key_path + (sb.unit ? ".unit" : ""),
                          "cannot convert " + std::string(bs.unit) + " to " + dbc_unit + " (give scale: instead)");
    }
    b.slots[i] = {si, scale, sb.offset};
  }
  if (msg == nullptr) return;
  if (msg->signals.size() > kMaxMessageSignals)
    throw ConfigError("signals." + std::string(gi.name), "message " + msg->name + " has " +
                                                            std::to_string(msg->signals.size()) + " signals; the bench binds messages of up to " +
                                                            std::to_string(kMaxMessageSignals));
  b.message = static_cast<std::size_t>(msg - dbc_->messages.data());
  for (const Signal& s : msg->signals) b.defaults.push_back(s.offset);
  by_id_.emplace_back(key(msg->id, msg->extended), g);
  bound_[static_cast<std::size_t>(g)] = std::move(b);
}

const Message* Catalogue::messageOf(Group g) const {
  const auto& b = bound_[static_cast<std::size_t>(g)];
  return b ? &dbc_->messages[b->message] : nullptr;
}

const Signal* Catalogue::signalOf(Group g, std::size_t slot) const {
  const auto& b = bound_[static_cast<std::size_t>(g)];
  if (!b || slot >= kMaxGroupSignals || b->slots[slot].dbc_signal < 0) return nullptr;
  return &dbc_->messages[b->message].signals[static_cast<std::size_t>(b->slots[slot].dbc_signal)];
}

bool Catalogue::encode(Group g, const GroupValues& values, CanFrame& out) const {
  const auto& b = bound_[static_cast<std::size_t>(g)];
  if (!b) return false;
  double physical[kMaxMessageSignals];
  const std::size_t n = b->defaults.size();  // <= kMaxMessageSignals, checked in bind()
  std::copy_n(b->defaults.begin(), n, physical);
  for (std::size_t i = 0; i < kMaxGroupSignals; ++i)
    if (const Slot& s = b->slots[i]; s.dbc_signal >= 0)
      physical[s.dbc_signal] = values[i] * s.scale + s.offset;
  codecs_[b->message].encode({physical, n}, out);
  return true;
}

DecodeStatus Catalogue::decode(const CanFrame& frame, Group& group, GroupValues& values) const {
  const std::uint32_t k = key(frame.id, frame.extended);
  const auto it = std::lower_bound(by_id_.begin(), by_id_.end(), std::pair{k, Group::Sync},
                                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (it == by_id_.end() || it->first != k) return DecodeStatus::UnknownId;
  group = it->second;
  const Bound& b = *bound_[static_cast<std::size_t>(group)];
  const SignalCodec& codec = codecs_[b.message];
  if (frame.rtr || frame.fd != (codec.message().dlc > 8)) return DecodeStatus::WrongKind;
  if (frame.len != codec.message().dlc) return DecodeStatus::WrongLength;
  for (std::size_t i = 0; i < kMaxGroupSignals; ++i) {
    const Slot& s = b.slots[i];
    values[i] = s.dbc_signal >= 0 ? (codec.physical(frame, static_cast<std::size_t>(s.dbc_signal)) - s.offset) / s.scale
                                  : std::nan("");
  }
  return DecodeStatus::Ok;
}

}  // namespace hil::fwif
