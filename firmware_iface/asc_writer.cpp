#include "firmware_iface/asc_writer.hpp"

#include <ctime>
#include <stdexcept>

namespace hil::fwif {
namespace {

constexpr std::size_t kChunk = 1 << 16;  // bytes of whole lines per write

}  // namespace

AscWriter::AscWriter(const std::filesystem::path& path, std::int64_t start_unix_s) : f_(std::fopen(path.c_str(), "w")) {
  if (f_ == nullptr) throw std::runtime_error(path.string() + ": cannot create");
  std::setvbuf(f_, nullptr, _IONBF, 0);  // pending_ is the buffer
  const std::time_t start = static_cast<std::time_t>(start_unix_s);
  std::tm utc{};
  ::gmtime_r(&start, &utc);
  char date[64];
  std::strftime(date, sizeof date, "%a %b %d %H:%M:%S %Y", &utc);
  pending_ = std::string("date ") + date + "\nbase hex  timestamps absolute\nno internal events logged\n";
}

AscWriter::~AscWriter() {
  flush();
  std::fclose(f_);
}

void AscWriter::write(SimTime t, int channel, bool tx, const CanFrame& f) {
  char head[96];
  const long long us = t.count() < 0 ? 0 : t.count();
  const char* dir = tx ? "Tx" : "Rx";
  char id[16];
  std::snprintf(id, sizeof id, "%X%s", f.id, f.extended ? "x" : "");
  if (f.fd) {  // "t CANFD ch dir id  brs esi dlc len bytes…": the fields python-can and CANalyzer read
    std::snprintf(head, sizeof head, "%4lld.%06lld CANFD %3d %s %10s %33s %d %d %x %2d", us / 1'000'000, us % 1'000'000, channel, dir,
                  id, "", f.brs ? 1 : 0, 0, dlcFor(f.len), f.len);
    pending_ += head;
    appendHex(pending_, payload(f), ' ');
    pending_ += "   0    0       0 0 0 0 0 0\n";  // message duration, length in bits, flags, CRC, …: not known
  } else {
    std::snprintf(head, sizeof head, "%4lld.%06lld %d  %-15s %s   %c %d", us / 1'000'000, us % 1'000'000, channel, id, dir,
                  f.rtr ? 'r' : 'd', f.len);
    pending_ += head;
    if (!f.rtr) appendHex(pending_, payload(f), ' ');
    pending_ += '\n';
  }
  if (pending_.size() >= kChunk) flush();
}

bool AscWriter::flush() {
  if (!pending_.empty()) ok_ = std::fwrite(pending_.data(), 1, pending_.size(), f_) == pending_.size() && ok_;
  pending_.clear();
  return ok_ && std::ferror(f_) == 0;
}

}  // namespace hil::fwif
