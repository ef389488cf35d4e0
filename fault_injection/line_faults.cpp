#include "fault_injection/line_faults.hpp"

namespace hil::faults {

void damageLine(std::string& line, LineDamage how, Rng& rng) {
  const std::size_t star = line.rfind('*');
  const std::size_t body_end = star == std::string::npos ? line.size() : star;  // '$' + body
  switch (how) {
    case LineDamage::Checksum:  // the body intact, its checksum off by one hex digit
      if (star != std::string::npos && star + 2 < line.size()) line[star + 2] = line[star + 2] == '0' ? '1' : '0';
      break;
    case LineDamage::Character:  // one body character replaced by another printable one
      if (body_end > 1) {
        const std::size_t at = 1 + rng.below(body_end - 1);
        line[at] = static_cast<char>(line[at] == '~' ? '!' : line[at] + 1);
      }
      break;
    case LineDamage::Cut:  // the line stops partway, before its checksum
      line = line.substr(0, 1 + rng.below(std::max<std::size_t>(body_end, 2) - 1)) + "\r\n";
      break;
    case LineDamage::Noise: {  // bytes at a wrong baud rate: no '$', no line structure
      std::string noise(8 + rng.below(40), '\0');
      for (char& c : noise) {
        c = static_cast<char>(rng.below(256));
        if (c == '$' || c == '\r' || c == '\n') c = '?';
      }
      line = noise + "\r\n";
      break;
    }
  }
}

void LineFaults::line(SimTime, std::string& line) {
  for (ActiveFault& f : schedule_.faults()) {
    if (!f.active || f.def.target != Target::Gnss || f.def.mode != Mode::Garbage) continue;
    damageLine(line, static_cast<LineDamage>(f.line_rng.below(4)), f.line_rng);
  }
}

}  // namespace hil::faults
