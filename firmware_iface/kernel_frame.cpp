#include "firmware_iface/kernel_frame.hpp"

#include <cstring>

#include <linux/can.h>

namespace hil::fwif {

static_assert(sizeof(can_frame) == kClassicMtu && sizeof(canfd_frame) == kFdMtu);

std::size_t toKernel(const CanFrame& f, std::span<std::uint8_t> out) {
  if (!sendable(f) || out.size() < kFdMtu) return 0;
  canid_t id = f.extended ? (f.id & CAN_EFF_MASK) | CAN_EFF_FLAG : f.id & CAN_SFF_MASK;
  if (f.rtr && !f.fd) id |= CAN_RTR_FLAG;
  if (f.fd) {
    canfd_frame k{};
    k.can_id = id;
    k.len = f.len;
    k.flags = static_cast<__u8>(CANFD_FDF | (f.brs ? CANFD_BRS : 0));
    std::memcpy(k.data, f.data.data(), f.len);
    std::memcpy(out.data(), &k, sizeof k);
    return sizeof k;
  }
  can_frame k{};
  k.can_id = id;
  k.len = f.len;
  std::memcpy(k.data, f.data.data(), f.len);
  std::memcpy(out.data(), &k, sizeof k);
  return sizeof k;
}

std::optional<KernelFrame> fromKernel(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kClassicMtu && bytes.size() != kFdMtu) return std::nullopt;
  canid_t id = 0;
  std::memcpy(&id, bytes.data(), sizeof id);
  KernelFrame k;
  CanFrame& f = k.frame;
  k.error = (id & CAN_ERR_FLAG) != 0;
  f.extended = (id & CAN_EFF_FLAG) != 0;
  f.id = f.extended ? id & CAN_EFF_MASK : id & CAN_SFF_MASK;
  f.len = bytes[4];
  if (bytes.size() == kFdMtu) {
    f.fd = true;
    f.brs = (bytes[5] & CANFD_BRS) != 0;
    if (!validLength(f.len, true)) return std::nullopt;
  } else {
    f.rtr = (id & CAN_RTR_FLAG) != 0;
    if (f.len > 8) return std::nullopt;
  }
  std::memcpy(f.data.data(), bytes.data() + 8, f.len);
  return k;
}

}  // namespace hil::fwif
