#include "firmware_iface/frame_log.hpp"

#include <fstream>
#include <stdexcept>

#include "common/error.hpp"
#include "firmware_iface/pcapng_writer.hpp"

namespace hil::fwif {

std::string_view channelName(Direction d) { return d == Direction::ToFirmware ? "b2f" : "f2b"; }

static std::FILE* create(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(p.string() + ": cannot create");
  std::setvbuf(f, nullptr, _IOFBF, 1 << 16);
  return f;
}

FrameLog::FrameLog(const Paths& paths) : sim_(create(paths.candump)) {
  if (!paths.wall_candump.empty()) wall_.reset(create(paths.wall_candump));
  if (!paths.pcapng.empty())
    pcap_ = std::make_unique<PcapngWriter>(paths.pcapng, std::vector<std::string>{"b2f", "f2b"});
}

FrameLog::~FrameLog() = default;

static void line(std::FILE* f, std::int64_t us, std::string_view channel, const std::string& frame) {
  const std::int64_t sec = us / 1'000'000, frac = us % 1'000'000;
  std::fprintf(f, "(%lld.%06lld) %.*s %s\n", static_cast<long long>(sec), static_cast<long long>(frac),
               static_cast<int>(channel.size()), channel.data(), frame.c_str());
}

void FrameLog::write(SimTime sim, std::int64_t wall_ns, Direction dir, const CanFrame& frame) {
  const std::string text = toCandump(frame);
  line(sim_.get(), sim.count(), channelName(dir), text);
  if (wall_) line(wall_.get(), wall_ns / 1000, channelName(dir), text);
  if (pcap_) pcap_->write(dir == Direction::ToFirmware ? 0 : 1, static_cast<std::uint64_t>(sim.count()), frame);
  ++frames_;
}

void FrameLog::flush() {
  std::fflush(sim_.get());
  if (wall_) std::fflush(wall_.get());
  if (pcap_) pcap_->flush();
}

std::vector<LoggedFrame> readCandumpLog(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), "cannot open the file");
  std::vector<LoggedFrame> out;
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    if (text.empty()) continue;
    auto fail = [&](const std::string& why) { throw ConfigError(path.string() + ":" + std::to_string(n), why); };
    long long sec = 0, usec = 0;
    char channel[32] = {}, frame[160] = {};
    int used = 0;
    if (std::sscanf(text.c_str(), "(%lld.%6lld) %31s %159s%n", &sec, &usec, channel, frame, &used) != 4)
      fail("expected '(sec.usec) CHANNEL ID#DATA'");
    const auto parsed = fromCandump(frame);
    if (!parsed) fail(std::string("malformed frame '") + frame + "'");
    out.push_back({SimTime::us(sec * 1'000'000 + usec), channel, *parsed, n});
  }
  return out;
}

}  // namespace hil::fwif
