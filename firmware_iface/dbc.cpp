#include "firmware_iface/dbc.hpp"

#include <algorithm>

namespace hil::fwif {

int Message::signalIndex(const std::string& n) const {
  for (std::size_t i = 0; i < signals.size(); ++i)
    if (signals[i].name == n) return static_cast<int>(i);
  return -1;
}

const Signal* Message::multiplexor() const {
  for (const Signal& s : signals)
    if (s.is_multiplexor && !s.mux_value) return &s;
  return nullptr;
}

const Message* Dbc::find(std::uint32_t id, bool extended) const {
  for (const Message& m : messages)
    if (m.id == id && m.extended == extended) return &m;
  return nullptr;
}

const Message* Dbc::find(const std::string& name) const {
  for (const Message& m : messages)
    if (m.name == name) return &m;
  return nullptr;
}

const AttributeDef* Dbc::attributeDef(const std::string& name) const {
  for (const AttributeDef& d : attribute_defs)
    if (d.name == name) return &d;
  return nullptr;
}

std::optional<AttributeValue> Dbc::attribute(const Message& m, const std::string& name) const {
  if (auto it = m.attributes.find(name); it != m.attributes.end()) return it->second;
  if (const AttributeDef* d = attributeDef(name)) return d->default_value;
  return std::nullopt;
}

int Dbc::cycleTimeMs(const Message& m) const {
  const auto v = attribute(m, "GenMsgCycleTime");
  if (!v) return 0;
  if (const auto* i = std::get_if<std::int64_t>(&*v)) return static_cast<int>(*i);
  if (const auto* d = std::get_if<double>(&*v)) return static_cast<int>(*d);
  return 0;
}

}  // namespace hil::fwif
