#include "bench/firmware_attachment.hpp"

#include <elf.h>
#include <link.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include "common/error.hpp"
#include "common/hash.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/cobs_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/serial_port.hpp"
#include "firmware_iface/slcan_transport.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

std::uint64_t fileHash(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  Fnv1a h;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) h.bytes(buf, static_cast<std::size_t>(in.gcount()));
  return h.digest();
}

// Where the executable's GNU build-id note lies in memory (the linker's hash of its contents).
struct BuildId {
  const char* bytes = nullptr;
  std::size_t size = 0;
};

int findBuildId(dl_phdr_info* info, std::size_t, void* out) {
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* notes = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    for (std::size_t at = 0; at + sizeof(ElfW(Nhdr)) <= ph.p_memsz;) {
      ElfW(Nhdr) n;
      std::memcpy(&n, notes + at, sizeof n);
      const std::size_t name_at = at + sizeof n, desc_at = name_at + ((n.n_namesz + 3) & ~3u);
      if (n.n_type == NT_GNU_BUILD_ID && n.n_namesz == 4 && std::memcmp(notes + name_at, "GNU", 4) == 0) {
        *static_cast<BuildId*>(out) = {notes + desc_at, n.n_descsz};
        break;
      }
      at = desc_at + ((n.n_descsz + 3) & ~3u);
    }
  }
  return 1;  // the first object listed is the executable itself: stop there
}

// The in-process firmware is the bench's own executable: FNV-1a of its build-id, read from
// memory (hashing the 60 MB file took 12 % of an in-process run); of the file when it has none.
std::uint64_t selfHash() {
  static const std::uint64_t hash = [] {
    BuildId id;
    dl_iterate_phdr(findBuildId, &id);
    if (id.size == 0) return fileHash("/proc/self/exe");
    Fnv1a h;
    h.bytes(id.bytes, id.size);
    return h.digest();
  }();
  return hash;
}

// The program's arguments with "{link}" replaced by `url` (appended when absent).
std::vector<std::string> commandWithLink(const std::string& command, const std::string& url) {
  std::vector<std::string> argv = splitCommand(command);
  if (argv.empty()) throw ConfigError("firmware", "exec: needs a program");
  bool substituted = false;
  for (std::string& a : argv)
    if (const auto at = a.find("{link}"); at != std::string::npos) {
      a.replace(at, 6, url);
      substituted = true;
    }
  if (!substituted) argv.push_back(url);
  return argv;
}

}  // namespace

AttachedFirmware::AttachedFirmware(const FirmwareSpec& spec, const std::filesystem::path& out,
                                   const volatile std::sig_atomic_t* interrupted)
    : interrupted_(interrupted) {
  switch (spec.kind) {
    case FirmwareSpec::Kind::Reference: startInProcess(); break;
    case FirmwareSpec::Kind::Exec: startProgram(spec, out); break;
    case FirmwareSpec::Kind::Qemu: startQemu(spec.command, spec.link, out); break;
    case FirmwareSpec::Kind::Board: attachBoard(spec.link); break;
  }
}

void AttachedFirmware::attachBoard(const std::string& url) {
  try {
    link_ = fwif::openTransport(url);  // socketcan://, slcan://, cobs://: a missing, busy or wrong device says so
  } catch (const fwif::TransportError& e) {
    throw ConfigError("link", e.what());
  }
  on_bus_ = true;
  identity_ = "a board on " + url;
}

AttachedFirmware::~AttachedFirmware() {
  child_.reset();  // killed before its link goes
  if (!socket_path_.empty()) ::unlink(socket_path_.c_str());
  if (pty_slave_ >= 0) ::close(pty_slave_);
}

void AttachedFirmware::startInProcess() {
  link_ = hub_.open("firmware");
  firmware_end_ = hub_.open("firmware");
  in_process_ = std::make_unique<fwlink::LinkedFirmware>(*firmware_end_);
  identity_ = "hilbench reference firmware, in-process over inproc://firmware";
  hash_ = selfHash();
}

std::string AttachedFirmware::openLink(const std::string& link) {
  if (link.empty() || link == "unix" || link.rfind("unix?", 0) == 0) {  // "unix?spin_us=50": both ends spin
    socket_path_ = "/tmp/hilbench-" + std::to_string(::getpid()) + ".sock";
    const std::string url = "unix://" + socket_path_ + (link.size() > 4 ? link.substr(4) : "");
    const fwif::LinkUrl parsed = fwif::LinkUrl::parse(url);
    parsed.allowOnly({"spin_us"});
    spin_ = std::chrono::microseconds(parsed.number("spin_us", 0, 0, 1000000));
    listener_ = std::make_unique<fwif::UnixListener>(socket_path_);
    return url;
  }
  if (link.rfind("socketcan://", 0) == 0) {
    try {
      link_ = fwif::openTransport(link);
    } catch (const fwif::TransportError& e) {
      throw ConfigError("link", e.what());
    }
    on_bus_ = true;
    return link;
  }
  if (link == "slcan://pty" || link == "cobs://pty") {  // a serial line as a board has it: the program opens the pty's slave
    const bool slcan = link[0] == 's';
    fwif::PtyPair pty;
    try {
      pty = fwif::openPtyPair(slcan ? "slcan" : "cobs");
    } catch (const fwif::TransportError& e) {
      throw ConfigError("link", e.what());
    }
    pty_slave_ = pty.slave;  // held open until the program has it, so the master sees no hang-up
    if (slcan) {
      link_ = std::make_unique<fwif::SlcanTransport>(pty.master, fwif::SlcanTransport::Role::Host, "slcan+pty://" + pty.name);
      return "slcan://" + pty.name + "?role=device";
    }
    link_ = std::make_unique<fwif::CobsTransport>(pty.master, "cobs+pty://" + pty.name);
    return "cobs://" + pty.name;
  }
  throw ConfigError("link", "'" + link + "': an exec firmware attaches over unix, socketcan://IFACE, slcan://pty or cobs://pty");
}

void AttachedFirmware::startProgram(const FirmwareSpec& spec, const std::filesystem::path& out) {
  const std::string url = openLink(spec.link);
  const std::vector<std::string> argv = commandWithLink(spec.command, url);
  try {
    child_ = std::make_unique<ChildProcess>(argv, out.empty() ? "" : (out / "firmware.stderr.log").string(), kFirmwareOutputLimit);
  } catch (const std::runtime_error& e) {
    throw ConfigError("firmware", e.what());
  }
  identity_ = spec.command + " over " + url;
  hash_ = fileHash(findProgram(argv[0]));
  if (listener_) awaitConnection(url);
  if (auto* slcan = dynamic_cast<fwif::SlcanTransport*>(link_.get()); slcan != nullptr && pty_slave_ >= 0) awaitSlcanDevice(*slcan, url);
}

// The program opens the pty's slave when it is ready, and a device flushes what came before
// (a serial port's stale bytes): the opening (C, Sn, O) is repeated until the device answers it.
void AttachedFirmware::awaitSlcanDevice(fwif::SlcanTransport& slcan, const std::string& url) {
  for (int waited = 0; waited < 100 && child_->running() && !interrupted(); ++waited) {  // 10 s
    slcan.openChannel();
    for (const auto until = std::chrono::steady_clock::now() + 100ms; std::chrono::steady_clock::now() < until;)
      slcan.receive(10ms);  // the replies; frames from before the run are not the run's
    if (slcan.openingAnswered()) return;
  }
  failure_ = interrupted() ? "interrupted (SIGINT/SIGTERM) while waiting for the firmware on " + url
                          : "the firmware on " + url + " never answered SLCAN's opening" + (child_->running() ? " within 10 s" : " (it exited)");
  link_.reset();
}

void AttachedFirmware::awaitConnection(const std::string& url) {
  for (int waited = 0; waited < 100 && !link_ && !interrupted(); ++waited) {  // 10 s for the firmware to connect
    if (auto accepted = listener_->accept(100ms)) {
      accepted->setSpin(spin_);
      link_ = std::move(accepted);
    } else if (!child_->running()) {
      break;
    }
  }
  if (!link_ && interrupted()) failure_ = "interrupted (SIGINT/SIGTERM) while waiting for the firmware to connect to " + url;
  else if (!link_) failure_ = "the firmware did not connect to " + url + (child_->running() ? " within 10 s" : " (it exited)");
}

namespace {

// "QEMU emulator version 7.2.22 (…)", the first line `qemu --version` prints.
std::string qemuVersion(const std::string& qemu) {
  try {
    ChildProcess v({qemu, "--version"});
    if (v.wait(std::chrono::seconds(5)) == 0) {
      const std::string text = v.stderrText();
      return text.substr(0, text.find('\n'));
    }
  } catch (const std::runtime_error&) {
  }
  return "qemu-system-arm (version unknown)";
}

}  // namespace

void AttachedFirmware::startQemu(const std::string& elf, const std::string& framing, const std::filesystem::path& out) {
  if (!std::filesystem::is_regular_file(elf)) throw ConfigError("firmware", "qemu:" + elf + ": no such file");
  const std::string qemu = findProgram("qemu-system-arm");
  if (::access(qemu.c_str(), X_OK) != 0)
    throw ConfigError("firmware", "qemu: qemu-system-arm not found (Debian: apt-get install qemu-system-arm)");
  socket_path_ = "/tmp/hilbench-" + std::to_string(::getpid()) + "-usart.sock";
  ::unlink(socket_path_.c_str());
  // One emulated instruction per 8 ns (-icount): the firmware's cycle counts are the same run to
  // run. QEMU listens on the USART's socket; semihosting prints a guest fault to its stderr.
  const std::vector<std::string> argv{qemu, "-M", "netduinoplus2", "-nographic", "-monitor", "none",
                                      "-semihosting-config", "enable=on,target=native", "-icount", "shift=3,align=off,sleep=off",
                                      "-chardev", "socket,id=usart1,path=" + socket_path_ + ",server=on,wait=off",
                                      "-serial", "chardev:usart1", "-kernel", elf};
  try {
    child_ = std::make_unique<ChildProcess>(argv, out.empty() ? "" : (out / "firmware.stderr.log").string(), kFirmwareOutputLimit);
  } catch (const std::runtime_error& e) {
    throw ConfigError("firmware", e.what());
  }
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  identity_ = elf + " under " + qemuVersion(qemu) + ": " + command;
  hash_ = fileHash(elf);
  emulated_ = true;
  std::string why;
  for (int waited = 0; waited < 100 && !link_ && child_->running() && !interrupted(); ++waited) {  // 10 s for QEMU to listen
    try {
      const int fd = fwif::connectUnix(socket_path_, SOCK_STREAM, 100ms);
      if (framing == "slcan")
        link_ = std::make_unique<fwif::SlcanTransport>(fd, fwif::SlcanTransport::Role::Host, "slcan+unix://" + socket_path_);
      else
        link_ = std::make_unique<fwif::CobsTransport>(fd, "cobs+unix://" + socket_path_);
    } catch (const fwif::TransportError& e) {
      why = e.what();
    }
  }
  if (!link_ && interrupted()) {
    failure_ = "interrupted (SIGINT/SIGTERM) while waiting for QEMU to open " + socket_path_;
  } else if (!link_) {
    const bool running = child_->running();
    failure_ = "QEMU did not open the USART's socket " + socket_path_ + (running ? " within 10 s (" + why + ")" : "");
    if (!running) failure_ += ": " + exitNote();
  }
}

std::string AttachedFirmware::exitNote() {
  if (!child_) return "";
  const int status = child_->wait(std::chrono::milliseconds(500));  // a closed link: it is going
  if (status < 0) return "";
  std::string note = std::string(emulated_ ? "QEMU" : "the firmware") + " " + child_->howItEnded();
  const std::string err = child_->stderrText();
  if (const auto at = err.rfind("FAULT:"); at != std::string::npos) note += ": " + err.substr(at, err.find('\n', at) - at);
  return note;
}

void AttachedFirmware::adjust(fwif::LockstepOptions& lockstep) const {
  if (!on_bus_ && !emulated_) return;
  // On a bus a firmware still starting misses frames; QEMU's USART drops the bytes that come
  // before the guest enables it. The first SYNC is repeated until answered (a mangled one is
  // a bad line to the firmware, a repeated answer a stale STEP_DONE to the bench).
  lockstep.first_sync_retry = std::chrono::milliseconds(100);  // until the firmware is listening
  lockstep.first_step_timeout = std::chrono::milliseconds(10000);
}

}  // namespace hil::bench
