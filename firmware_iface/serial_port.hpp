#pragma once
// Opens a serial device (or a pty) in raw mode the way a CAN adapter needs it: 8N1, no flow
// control, no echo or line editing, non-blocking, at the given baud rate (ignored by ptys),
// and locked (flock): a line another program holds is busy, not shared.

#include <string>

namespace hil::fwif {

// Returns the open file descriptor; throws TransportError with the device (as scheme://path)
// and the reason.
int openSerialPort(const std::string& path, long baud, const std::string& scheme);

// A pseudo-terminal pair, its slave raw (as a serial line), the master non-blocking, both
// close-on-exec: the bench keeps the master, a reader or a firmware opens `name`.
struct PtyPair {
  int master = -1, slave = -1;
  std::string name;  // the slave's path, /dev/pts/N
};
// Throws TransportError naming `scheme` and the reason.
PtyPair openPtyPair(const std::string& scheme);

}  // namespace hil::fwif
