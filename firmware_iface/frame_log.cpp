#include "firmware_iface/frame_log.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "common/error.hpp"
#include "firmware_iface/asc_writer.hpp"
#include "firmware_iface/pcapng_writer.hpp"

namespace hil::fwif {

std::string_view channelName(Direction d) { return d == Direction::ToFirmware ? "b2f" : "f2b"; }

// A text file written in whole lines: lines gather in memory and go out 64 KiB at a time, each
// write ending at a line's end.
class FrameLog::LineFile {
 public:
  explicit LineFile(const std::filesystem::path& p) : f_(std::fopen(p.c_str(), "w")) {
    if (f_ == nullptr) throw std::runtime_error(p.string() + ": cannot create");
    std::setvbuf(f_, nullptr, _IONBF, 0);  // the lines below are the buffer
  }
  ~LineFile() {
    flush();
    std::fclose(f_);
  }
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  void line(std::int64_t us, std::string_view channel, const std::string& frame) {
    const std::int64_t sec = us / 1'000'000, frac = us % 1'000'000;
    char stamp[48];
    const int n = std::snprintf(stamp, sizeof stamp, "(%lld.%06lld) ", static_cast<long long>(sec), static_cast<long long>(frac));
    pending_.append(stamp, static_cast<std::size_t>(n)).append(channel).append(" ").append(frame).append("\n");
    if (pending_.size() >= kChunk) flush();
  }
  bool flush() {
    if (!pending_.empty()) ok_ = std::fwrite(pending_.data(), 1, pending_.size(), f_) == pending_.size() && ok_;
    pending_.clear();
    return ok_ && std::ferror(f_) == 0;
  }

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  std::FILE* f_;
  std::string pending_;
  bool ok_ = true;
};

FrameLog::FrameLog(const Paths& paths) : sim_(std::make_unique<LineFile>(paths.candump)), start_unix_us_(paths.start_unix_us) {
  if (!paths.wall_candump.empty()) wall_ = std::make_unique<LineFile>(paths.wall_candump);
  if (!paths.pcapng.empty())
    pcap_ = std::make_unique<PcapngWriter>(paths.pcapng, std::vector<std::string>{"b2f", "f2b"});
  if (!paths.asc.empty()) asc_ = std::make_unique<AscWriter>(paths.asc, paths.start_unix_us / 1'000'000);
}

FrameLog::~FrameLog() = default;

void FrameLog::write(SimTime sim, std::int64_t wall_ns, Direction dir, const CanFrame& frame) {
  const std::string text = toCandump(frame);
  sim_->line(sim.count(), channelName(dir), text);
  if (wall_) wall_->line(wall_ns / 1000, channelName(dir), text);
  if (pcap_) pcap_->write(dir == Direction::ToFirmware ? 0 : 1, static_cast<std::uint64_t>(start_unix_us_ + sim.count()), frame);
  if (asc_) asc_->write(sim, dir == Direction::ToFirmware ? 1 : 2, dir == Direction::ToFirmware, frame);
  ++frames_;
}

bool FrameLog::flush() {
  bool ok = sim_->flush();
  if (wall_) ok = wall_->flush() && ok;
  if (pcap_) ok = pcap_->flush() && ok;
  if (asc_) ok = asc_->flush() && ok;
  return ok;
}

// "(sec.usec) CHANNEL FRAME": six fraction digits, nothing after the frame.
static bool parseLine(std::string_view t, LoggedFrame& out) {
  if (t.size() < 4 || t[0] != '(') return false;
  const auto close = t.find(')');
  const auto dot = t.find('.');
  if (close == std::string_view::npos || dot == std::string_view::npos || dot > close || close - dot != 7) return false;
  // Digits only: from_chars would take "-45677" as a fraction (a negative time; found by fuzzing).
  const auto digits = [](std::string_view d) { return !d.empty() && d.find_first_not_of("0123456789") == std::string_view::npos; };
  if (!digits(t.substr(1, dot - 1)) || !digits(t.substr(dot + 1, close - dot - 1))) return false;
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
    const bool cut = in.eof();  // no newline after it: the writer was killed mid-line
    if (!parseLine(text, lf)) {
      if (cut) break;
      throw ConfigError(path.string() + ":" + std::to_string(n), "expected '(sec.usec) CHANNEL ID#DATA', got '" + text + "'");
    }
    out.push_back(std::move(lf));
  }
  return out;
}

}  // namespace hil::fwif
