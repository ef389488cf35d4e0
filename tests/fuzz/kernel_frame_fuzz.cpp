// Fuzz target: the unix:// (and AF_CAN) datagram decoder — SocketCAN's can_frame/canfd_frame
// layout. Any datagram is refused or read as a frame a link can carry, and that frame's layout
// reads back to it.
#include <array>

#include "firmware_iface/kernel_frame.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

std::vector<std::string> seeds() {
  using namespace hil::fwif;
  std::vector<std::string> out;
  for (const CanFrame& f : {CanFrame{.id = 0x123, .len = 8, .data = {1, 2, 3}},
                            CanFrame{.id = 0x1ABCDE0F, .extended = true, .len = 2},
                            CanFrame{.id = 0x7FF, .rtr = true, .len = 4},
                            CanFrame{.id = 0x200, .fd = true, .brs = true, .len = 48}}) {
    std::array<std::uint8_t, kFdMtu> buf{};
    const std::size_t n = toKernel(f, buf);
    out.emplace_back(reinterpret_cast<const char*>(buf.data()), n);
  }
  return out;
}

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::fwif;
  const auto k = fromKernel({data, size});
  if (!k || k->error) return 0;
  hil::fuzz::require(sendable(k->frame), "a decoded datagram is a frame a link can carry");
  std::array<std::uint8_t, kFdMtu> buf{};
  const std::size_t n = toKernel(k->frame, buf);
  hil::fuzz::require(n == kClassicMtu || n == kFdMtu, "a frame's layout is a can_frame or a canfd_frame");
  const auto back = fromKernel({buf.data(), n});
  hil::fuzz::require(back && !back->error && back->frame == k->frame, "a frame's layout reads back to it");
  return 0;
}
