#pragma once
// inproc://NAME — two ends of a queue pair inside one process, for the in-process firmware.
// The hub that owns the named links is an object the bench run creates (no global registry):
// the first open of a name gets one end, the second the other, a third is refused. Safe to use
// from two threads. An in-process firmware in the bench's own thread runs its step between
// LockstepBench::begin() and finish(), so its frames move exactly at the step boundaries.

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "firmware_iface/transport.hpp"

namespace hil::fwif {

class InprocHub {
 public:
  // Throws TransportError when both ends of `name` are already open.
  std::unique_ptr<Transport> open(const std::string& name);

  struct Link;  // the queue pair behind one name (defined in the .cpp)

 private:
  std::mutex mu_;
  std::map<std::string, std::shared_ptr<Link>> links_;
};

}  // namespace hil::fwif
