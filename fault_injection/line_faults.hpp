#pragma once
// Faults on the serial lines the bench writes beside the link (a GNSS's NMEA sentences): while
// a `gnss` `garbage` window is open every sentence arrives damaged, as from a UART with noise on
// the wire or a wrong baud rate — a bad checksum, a changed character, a line cut short, or
// bytes that are no sentence at all. The other GNSS faults act on the fixes themselves (at the
// sample boundary), so the NMEA written from them shows them already.

#include <string>

#include "fault_injection/boundaries.hpp"
#include "fault_injection/fault_schedule.hpp"

namespace hil::faults {

enum class LineDamage : std::uint8_t { Checksum, Character, Cut, Noise };

// `line` ("$…*hh\r\n") damaged as `how` says, with `rng`'s draws; still ends "\r\n".
void damageLine(std::string& line, LineDamage how, Rng& rng);

class LineFaults final : public LineInterceptor {
 public:
  explicit LineFaults(FaultSchedule& schedule) : schedule_(schedule) {}
  void line(SimTime t, std::string& line) override;

 private:
  FaultSchedule& schedule_;
};

}  // namespace hil::faults
