#include "firmware_iface/frame_log.hpp"

#include <charconv>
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

bool FrameLog::flush() {
  bool ok = std::fflush(sim_.get()) == 0 && std::ferror(sim_.get()) == 0;
  if (wall_) ok = std::fflush(wall_.get()) == 0 && std::ferror(wall_.get()) == 0 && ok;
  if (pcap_) ok = pcap_->flush() && ok;
  return ok;
}

// "(sec.usec) CHANNEL FRAME": six fraction digits, nothing after the frame.
static bool parseLine(std::string_view t, LoggedFrame& out) {
  if (t.size() < 4 || t[0] != '(') return false;
  const auto close = t.find(')');
  const auto dot = t.find('.');
  if (close == std::string_view::npos || dot == std::string_view::npos || dot > close || close - dot != 7) return false;
  long long sec = 0, usec = 0;
  const auto r1 = std::from_chars(t.data() + 1, t.data() + dot, sec);
  const auto r2 = std::from_chars(t.data() + dot + 1, t.data() + close, usec);
  constexpr long long kMaxSeconds = 9'000'000'000'000LL;  // µs since the epoch must fit 64 bits
  if (r1.ptr != t.data() + dot || r2.ptr != t.data() + close || sec < 0 || sec > kMaxSeconds) return false;
  std::string_view rest = t.substr(close + 1);
  if (rest.empty() || rest[0] != ' ') return false;
  rest.remove_prefix(1);
  const auto space = rest.find(' ');
  if (space == std::string_view::npos || space == 0) return false;
  out.channel = std::string(rest.substr(0, space));
  const auto frame = fromCandump(rest.substr(space + 1));
  if (!frame) return false;
  out.frame = *frame;
  out.time = SimTime::us(sec * 1'000'000 + usec);
  return true;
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
    LoggedFrame lf;
    lf.line = n;
    if (!parseLine(text, lf))
      throw ConfigError(path.string() + ":" + std::to_string(n), "expected '(sec.usec) CHANNEL ID#DATA', got '" + text + "'");
    out.push_back(std::move(lf));
  }
  return out;
}

}  // namespace hil::fwif
