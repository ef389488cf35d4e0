#pragma once
// Opens a serial device (or a pty) in raw mode the way a CAN adapter needs it: 8N1, no flow
// control, no echo or line editing, non-blocking, at the given baud rate (ignored by ptys).

#include <string>

namespace hil::fwif {

// Returns the open file descriptor; throws TransportError with the device (as scheme://path)
// and the reason.
int openSerialPort(const std::string& path, long baud, const std::string& scheme);

}  // namespace hil::fwif
