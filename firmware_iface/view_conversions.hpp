#pragma once
// Conversions between the bench's group values (doubles, NaN where absent) and the typed views'
// members (bench_groups_views.hpp, generated). A value a member cannot hold converts to the
// nearest one it can, never to undefined behaviour: NaN reads as false or the zero enumerator,
// out-of-range values as the enum's lowest or highest underlying value.

#include <cmath>
#include <limits>
#include <type_traits>

#include "firmware_iface/bench_signals.hpp"

namespace hil::fwif::views::detail {

inline bool toBool(double v) { return !std::isnan(v) && v != 0.0; }

template <typename E>
E toEnum(double v) {
  using U = std::underlying_type_t<E>;
  using L = std::numeric_limits<U>;
  if (std::isnan(v)) return E{};
  if (v <= static_cast<double>(L::min())) return static_cast<E>(L::min());
  if (v >= static_cast<double>(L::max())) return static_cast<E>(L::max());  // 2^64 for uint64_t
  return static_cast<E>(static_cast<U>(std::round(v)));
}

inline double toDouble(bool b) { return b ? 1.0 : 0.0; }

template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
double toDouble(E e) {
  return static_cast<double>(static_cast<std::underlying_type_t<E>>(e));
}

inline GroupValues absentValues() {
  GroupValues v;
  v.fill(std::numeric_limits<double>::quiet_NaN());
  return v;
}

}  // namespace hil::fwif::views::detail
