#include "firmware_iface/pcapng_writer.hpp"

#include <stdexcept>

namespace hil::fwif {

namespace {

void u16(std::vector<std::uint8_t>& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void pad4(std::vector<std::uint8_t>& b) {
  while (b.size() % 4 != 0) b.push_back(0);
}
void option(std::vector<std::uint8_t>& b, std::uint16_t code, const std::vector<std::uint8_t>& value) {
  u16(b, code);
  u16(b, static_cast<std::uint16_t>(value.size()));
  b.insert(b.end(), value.begin(), value.end());
  pad4(b);
}

constexpr std::uint32_t kSectionHeader = 0x0A0D0D0A, kInterface = 1, kEnhancedPacket = 6;
constexpr std::uint16_t kLinkTypeCanSocketCan = 227;

}  // namespace

PcapngWriter::PcapngWriter(const std::filesystem::path& path, const std::vector<std::string>& interfaces)
    : f_(std::fopen(path.c_str(), "wb")) {
  if (f_ == nullptr) throw std::runtime_error(path.string() + ": cannot create");
  std::vector<std::uint8_t> shb;
  u32(shb, 0x1A2B3C4D);  // byte-order magic
  u16(shb, 1);
  u16(shb, 0);
  u32(shb, 0xFFFFFFFF);  // section length: unknown
  u32(shb, 0xFFFFFFFF);
  block(kSectionHeader, shb);
  for (const std::string& name : interfaces) {
    std::vector<std::uint8_t> idb;
    u16(idb, kLinkTypeCanSocketCan);
    u16(idb, 0);
    u32(idb, 72);  // snap length: the largest record
    option(idb, 2, {name.begin(), name.end()});  // if_name
    option(idb, 9, {6});                         // if_tsresol: microseconds
    u32(idb, 0);                                 // opt_endofopt
    block(kInterface, idb);
  }
}

PcapngWriter::~PcapngWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void PcapngWriter::block(std::uint32_t type, const std::vector<std::uint8_t>& body) {
  std::vector<std::uint8_t> b;
  const auto total = static_cast<std::uint32_t>(12 + body.size());
  u32(b, type);
  u32(b, total);
  b.insert(b.end(), body.begin(), body.end());
  u32(b, total);
  std::fwrite(b.data(), 1, b.size(), f_);
}

void PcapngWriter::write(std::uint32_t interface, std::uint64_t timestamp_us, const CanFrame& frame) {
  // SocketCAN pseudo-header: the ID is big-endian, unlike the rest of the block.
  std::vector<std::uint8_t> rec;
  std::uint32_t id = frame.extended ? (frame.id | 0x80000000u) : frame.id;
  if (frame.rtr) id |= 0x40000000u;
  for (int i = 3; i >= 0; --i) rec.push_back(static_cast<std::uint8_t>(id >> (8 * i)));
  rec.push_back(frame.len);
  rec.push_back(frame.fd ? static_cast<std::uint8_t>(0x04 | (frame.brs ? 0x01 : 0x00)) : 0);
  rec.push_back(0);
  rec.push_back(0);
  const std::size_t room = frame.fd ? 64 : 8;
  rec.insert(rec.end(), frame.data.begin(), frame.data.begin() + static_cast<std::ptrdiff_t>(room));
  for (std::size_t i = frame.len; i < room; ++i) rec[8 + i] = 0;

  std::vector<std::uint8_t> epb;
  u32(epb, interface);
  u32(epb, static_cast<std::uint32_t>(timestamp_us >> 32));
  u32(epb, static_cast<std::uint32_t>(timestamp_us));
  u32(epb, static_cast<std::uint32_t>(rec.size()));
  u32(epb, static_cast<std::uint32_t>(rec.size()));
  epb.insert(epb.end(), rec.begin(), rec.end());
  pad4(epb);
  block(kEnhancedPacket, epb);
}

bool PcapngWriter::flush() { return std::fflush(f_) == 0 && std::ferror(f_) == 0; }

}  // namespace hil::fwif
