#pragma once
// The firmware under test on the far end of the bench's link, in one place: the in-process
// reference firmware over inproc://, or a program started with the link's URL — listening on a
// unix:// socket the bench creates (waiting up to 10 s for it to connect) or on a CAN bus
// (socketcan://) — or an STM32F4 ELF under QEMU's netduinoplus2, its USART1 on a socket the
// bench connects to, binary frames or SLCAN over it (docs/link_framing.md) — or a board already
// running on a link URL (socketcan://, slcan://, cobs://). It knows what ran (in words,
// and the hash of its executable) and what its link needs from lockstep. On destruction a child
// process is stopped before its link goes.

#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/firmware_process.hpp"
#include "bench/scenario.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/lockstep.hpp"
#include "firmware_iface/transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::fwlink {
class LinkedFirmware;
}
namespace hil::fwif {
class SlcanTransport;
}

namespace hil::bench {

class AttachedFirmware {
 public:
  // Starts the firmware `spec` names; its stderr goes to `out`/firmware.stderr.log (`out`
  // empty: nowhere kept). Throws ConfigError when it cannot start (a bad link, no program); a
  // program that starts but never connects is no error: connected() is false, failure() says why.
  // `interrupted` (a signal handler's flag), when it turns non-zero, ends a wait for the
  // firmware to connect at once: interrupted() is then true.
  explicit AttachedFirmware(const FirmwareSpec& spec, const std::filesystem::path& out = {},
                            const volatile std::sig_atomic_t* interrupted = nullptr);
  ~AttachedFirmware();
  AttachedFirmware(const AttachedFirmware&) = delete;
  AttachedFirmware& operator=(const AttachedFirmware&) = delete;

  bool connected() const { return link_ != nullptr; }
  fwif::Transport& link() { return *link_; }  // only when connected()
  fwlink::LinkedFirmware* inProcess() { return in_process_.get(); }  // nullptr: another process
  const std::string& identity() const { return identity_; }          // what ran, over which link
  std::uint64_t hash() const { return hash_; }                        // FNV-1a of its executable (in-process: of the bench's build-id)
  const std::string& failure() const { return failure_; }            // why it never connected
  bool interrupted() const { return interrupted_ != nullptr && *interrupted_ != 0; }
  // How a firmware process ended, for a verdict's reason: "QEMU exited with status 3: FAULT:
  // CFSR …" (a guest fault's registers, from its stderr); "" while it runs or in-process.
  std::string exitNote();
  // What the link needs from lockstep: on a bus the first SYNC is repeated until it is heard.
  void adjust(fwif::LockstepOptions& lockstep) const;

 private:
  void startInProcess();
  void startProgram(const FirmwareSpec& spec, const std::filesystem::path& out);
  void startQemu(const std::string& elf, const std::string& framing, const std::filesystem::path& out);
  void attachBoard(const std::string& url);
  std::string openLink(const std::string& link);  // the URL the program is given
  void awaitConnection(const std::string& url);
  void awaitSlcanDevice(fwif::SlcanTransport& slcan, const std::string& url);

  fwif::InprocHub hub_;
  std::unique_ptr<fwif::Transport> link_, firmware_end_;
  std::unique_ptr<fwlink::LinkedFirmware> in_process_;
  std::unique_ptr<fwif::UnixListener> listener_;
  std::unique_ptr<ChildProcess> child_;
  std::string socket_path_, identity_, failure_;
  std::chrono::microseconds spin_{0};
  std::uint64_t hash_ = 0;
  bool emulated_ = false;  // under QEMU: a slow first step (boot), bytes at the emulated USART's pace
  bool on_bus_ = false;
  int pty_slave_ = -1;  // slcan://pty, cobs://pty: the slave's descriptor, closed with the attachment
  const volatile std::sig_atomic_t* interrupted_ = nullptr;
};

}  // namespace hil::bench
