#pragma once
// pcapng with LINKTYPE_CAN_SOCKETCAN (227): a section header, one interface description per
// direction (named, microsecond timestamps) and an enhanced packet block per frame, each frame
// as the SocketCAN pseudo-header wants it (big-endian CAN ID with EFF/RTR flags, length, FD
// flags, data padded to 8 or 64 bytes).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "firmware_iface/can_frame.hpp"

namespace hil::fwif {

class PcapngWriter {
 public:
  // One interface per name, in order; throws std::runtime_error when the file cannot be created.
  PcapngWriter(const std::filesystem::path& path, const std::vector<std::string>& interfaces);
  ~PcapngWriter();
  PcapngWriter(const PcapngWriter&) = delete;
  PcapngWriter& operator=(const PcapngWriter&) = delete;

  void write(std::uint32_t interface, std::uint64_t timestamp_us, const CanFrame& frame);
  bool flush();  // false when a write failed

 private:
  void block(std::uint32_t type, const std::vector<std::uint8_t>& body);
  std::FILE* f_;
};

}  // namespace hil::fwif
