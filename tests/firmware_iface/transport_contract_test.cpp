// One contract, every transport: order, no loss within a bounded window, deadlines, clean
// errors when the peer goes away, garbage counted and survived. SocketCAN runs where the kernel
// has AF_CAN and a vcan0 (the VM of scripts/vcan-vm); here it skips and says why.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "firmware_iface/cobs_transport.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/slcan_transport.hpp"
#include "firmware_iface/socketcan_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::fwif {
namespace {

using namespace std::chrono_literals;

struct LinkPair {
  std::unique_ptr<Transport> a, b;
  std::function<void()> inject_garbage;  // writes junk towards b; empty when the link cannot carry junk
  std::uint64_t garbage_items = 0;       // how many protocol errors that junk is
  bool peer_can_leave = true;            // false for a bus: nobody "hangs up" a CAN bus
  std::shared_ptr<void> keep;            // whatever must outlive the ends (the hub, a listener)
};

LinkPair makeInproc() {
  auto hub = std::make_shared<InprocHub>();
  LinkPair p;
  p.a = hub->open("contract");
  p.b = hub->open("contract");
  p.keep = hub;
  return p;
}

LinkPair makeUnix() {
  const std::string path = "/tmp/hil_contract_" + std::to_string(::getpid()) + ".sock";
  auto listener = std::make_shared<UnixListener>(path);
  LinkPair p;
  std::thread connector([&] { p.a = UnixTransport::connect(path, 2s); });
  p.b = listener->accept(5s);
  connector.join();
  const int raw = dynamic_cast<UnixTransport&>(*p.a).fd();
  p.inject_garbage = [raw] {
    const char junk[5] = {1, 2, 3, 4, 5};
    ::send(raw, junk, sizeof junk, MSG_NOSIGNAL);
  };
  p.garbage_items = 1;  // one datagram of the wrong size
  p.keep = listener;
  return p;
}

LinkPair makeSlcan() {
  int master = -1, slave = -1;
  char name[128];
  if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
  LinkPair p;
  p.a = std::make_unique<SlcanTransport>(LinkUrl::parse(std::string("slcan://") + name + "?baud=921600"));
  ::close(slave);  // the host end reopened it by path, through termios
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  auto device = std::make_unique<SlcanTransport>(master, SlcanTransport::Role::Device, "slcan://ptmx");
  p.b = std::move(device);
  // The host's C/S/O arrive at the device first; let it answer them.
  p.b->receive(20ms);
  p.a->receive(20ms);
  const std::string path = name;
  p.inject_garbage = [path] {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY);
    const char junk[] = "t12Z\rxyz\x01\x02\rT123\r";
    if (fd >= 0) (void)!::write(fd, junk, sizeof junk - 1), ::close(fd);
  };
  p.garbage_items = 3;  // a frame with a bad id, an unprintable line, a frame without its length
  return p;
}

LinkPair makeCobs() {
  int master = -1, slave = -1;
  char name[128];
  if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
  LinkPair p;
  p.a = std::make_unique<CobsTransport>(LinkUrl::parse(std::string("cobs://") + name + "?baud=921600"));
  ::close(slave);  // the host end reopened it by path, through termios
  p.b = std::make_unique<CobsTransport>(master, "cobs://ptmx");
  const std::string path = name;
  p.inject_garbage = [path] {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY);
    // A packet too short for a CRC, and one whose CRC is wrong (COBS-encoded, each ended by 0).
    const char junk[] = "\x03\x11\x22\x00\x05\x01\x02\x03\x04\x00";
    if (fd >= 0) (void)!::write(fd, junk, sizeof junk - 1), ::close(fd);
  };
  p.garbage_items = 2;
  return p;
}

LinkPair makeSocketCan() {
  LinkPair p;
  p.a = std::make_unique<SocketCanTransport>(LinkUrl::parse("socketcan://vcan0?fd=1"));
  p.b = std::make_unique<SocketCanTransport>(LinkUrl::parse("socketcan://vcan0?fd=1"));
  p.peer_can_leave = false;
  return p;
}

CanFrame frameNo(int i) {
  CanFrame f;
  f.extended = i % 3 == 1;
  f.id = f.extended ? 0x1ABC000u + static_cast<std::uint32_t>(i) : static_cast<std::uint32_t>(i % 0x7FF);
  f.len = static_cast<std::uint8_t>(i % 9);
  for (std::size_t k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(i * 7 + static_cast<int>(k));
  return f;
}

class TransportContract : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string& kind = GetParam();
    if (kind == "socketcan") {
      std::string why;
      // In the vcan VM (HIL_REQUIRE_SOCKETCAN=1) a missing SocketCAN is a failure, not a skip.
      const bool required = std::getenv("HIL_REQUIRE_SOCKETCAN") != nullptr;
      if (!SocketCanTransport::available(&why)) {
        if (required) FAIL() << "SocketCAN required but unavailable: " << why;
        GTEST_SKIP() << "SocketCAN unavailable here (" << why << "); the vcan VM tests run it";
      }
      try {
        link_ = makeSocketCan();
      } catch (const TransportError& e) {
        if (required) FAIL() << e.what();
        GTEST_SKIP() << e.what();
      }
      return;
    }
    link_ = kind == "inproc" ? makeInproc() : kind == "unix" ? makeUnix() : kind == "cobs" ? makeCobs() : makeSlcan();
  }
  LinkPair link_;
};

TEST_P(TransportContract, DeliversFramesInOrderBothWays) {
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(link_.a->send(frameNo(i)), IoStatus::Ok);
    const Received r = link_.b->receive(1s);
    ASSERT_EQ(r.status, IoStatus::Ok) << i;
    EXPECT_EQ(r.frame, frameNo(i)) << i;
    ASSERT_EQ(link_.b->send(frameNo(i + 1)), IoStatus::Ok);
    const Received back = link_.a->receive(1s);
    ASSERT_EQ(back.status, IoStatus::Ok);
    EXPECT_EQ(back.frame, frameNo(i + 1));
  }
  EXPECT_EQ(link_.a->stats().sent, 300u);
  EXPECT_EQ(link_.b->stats().received, 300u);
}

TEST_P(TransportContract, LosesNothingWithinABoundedWindow) {
  constexpr int kWindow = 32, kFrames = 3000;
  int next = 0;
  for (int sent = 0; sent < kFrames;) {
    for (int k = 0; k < kWindow; ++k) ASSERT_EQ(link_.a->send(frameNo(sent++)), IoStatus::Ok);
    for (int k = 0; k < kWindow; ++k) {
      const Received r = link_.b->receive(1s);
      ASSERT_EQ(r.status, IoStatus::Ok) << "frame " << next;
      ASSERT_EQ(r.frame, frameNo(next++));
    }
  }
  EXPECT_EQ(link_.b->stats().dropped, 0u);
}

TEST_P(TransportContract, CarriesRemoteAndFdFrames) {
  CanFrame rtr;
  rtr.id = 0x321;
  rtr.rtr = true;
  rtr.len = 4;
  CanFrame fd;
  fd.id = 0x12345;
  fd.extended = true;
  fd.fd = true;
  fd.brs = true;
  fd.len = 48;
  for (std::size_t k = 0; k < 48; ++k) fd.data[k] = static_cast<std::uint8_t>(k);
  for (const CanFrame& f : {rtr, fd}) {
    ASSERT_EQ(link_.a->send(f), IoStatus::Ok);
    const Received r = link_.b->receive(1s);
    ASSERT_EQ(r.status, IoStatus::Ok);
    EXPECT_EQ(r.frame, f);
  }
}

TEST_P(TransportContract, ReceiveWaitsUntilItsDeadlineAndNoLonger) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link_.b->receive(30ms).status, IoStatus::Timeout);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, 30ms);
  EXPECT_LT(waited, 5s);  // a hang, not a timing budget
  EXPECT_EQ(link_.b->receive(0us).status, IoStatus::Timeout);
}

TEST_P(TransportContract, ReportsClosedOnceThePeerGoesAway) {
  if (!link_.peer_can_leave) GTEST_SKIP() << "a CAN bus has no peer to hang up";
  ASSERT_EQ(link_.a->send(frameNo(5)), IoStatus::Ok);
  link_.a.reset();
  const Received pending = link_.b->receive(1s);  // what was sent before still arrives
  EXPECT_EQ(pending.status, IoStatus::Ok);
  EXPECT_EQ(link_.b->receive(2s).status, IoStatus::Closed);
  EXPECT_NE(link_.b->send(frameNo(6)), IoStatus::Ok);
}

// Sending first, before reading the hang-up (a guest that faulted while the bench was writing):
// the link says Closed, as on receive — not an error of the link itself.
TEST_P(TransportContract, ASendAfterThePeerWentAwayIsClosedNotALinkError) {
  if (!link_.peer_can_leave) GTEST_SKIP() << "a CAN bus has no peer to hang up";
  link_.a.reset();
  IoStatus s = IoStatus::Ok;
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (s == IoStatus::Ok && std::chrono::steady_clock::now() < deadline) s = link_.b->send(frameNo(7));
  EXPECT_EQ(s, IoStatus::Closed);
}

TEST_P(TransportContract, CountsGarbageAndKeepsWorking) {
  if (!link_.inject_garbage) GTEST_SKIP() << "this link carries only well-formed frames";
  link_.inject_garbage();
  ASSERT_EQ(link_.a->send(frameNo(8)), IoStatus::Ok);
  const Received r = link_.b->receive(1s);
  ASSERT_EQ(r.status, IoStatus::Ok);
  EXPECT_EQ(r.frame, frameNo(8));
  EXPECT_EQ(link_.b->stats().protocol_errors, link_.garbage_items);
}

TEST_P(TransportContract, RefusesFramesNoCanBusCarries) {
  CanFrame too_long;
  too_long.len = 9;
  CanFrame bad_fd;
  bad_fd.fd = true;
  bad_fd.len = 10;
  CanFrame fd_remote;
  fd_remote.fd = fd_remote.rtr = true;
  CanFrame wide_id;
  wide_id.id = 0x800;
  for (const CanFrame& f : {too_long, bad_fd, fd_remote, wide_id}) EXPECT_EQ(link_.a->send(f), IoStatus::Error);
  EXPECT_EQ(link_.a->sendAll(std::vector<CanFrame>{frameNo(1), too_long}), IoStatus::Error);
  EXPECT_EQ(link_.a->stats().send_failures, 5u);
  EXPECT_EQ(link_.b->receive(50ms).status, IoStatus::Timeout);  // nothing of them arrived
}

TEST(UnixTransport, SendAllReportsAPeerThatStoppedReading) {
  auto [a, b] = UnixTransport::pair();  // b never reads
  std::vector<CanFrame> many(20000, frameNo(3));
  EXPECT_EQ(a->sendAll(many), IoStatus::Timeout);
  EXPECT_LT(a->stats().sent, many.size());
  EXPECT_EQ(a->stats().send_failures, 1u);
}

TEST(UnixTransport, ListenerNeverDeletesWhatIsNotAStaleSocket) {
  const std::string path = "/tmp/hil_not_a_socket_" + std::to_string(::getpid());
  { std::ofstream(path) << "precious"; }
  EXPECT_THROW(UnixListener{path}, TransportError);
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
  { UnixListener first(path); }  // leaves nothing behind
  EXPECT_FALSE(std::filesystem::exists(path));
  UnixListener live(path);
  EXPECT_THROW(UnixListener{path}, TransportError);  // in use
}

TEST(UnixTransport, ConnectGivesUpWhenTheBenchNeverAccepts) {
  const std::string path = "/tmp/hil_backlog_" + std::to_string(::getpid());
  UnixListener listener(path);
  std::vector<std::unique_ptr<UnixTransport>> queued;
  const auto t0 = std::chrono::steady_clock::now();
  int refused = 0;
  for (int i = 0; i < 6; ++i) {
    try {
      queued.push_back(UnixTransport::connect(path, 100ms));
    } catch (const TransportError&) {
      ++refused;  // the backlog is full
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
}

INSTANTIATE_TEST_SUITE_P(Backends, TransportContract, ::testing::Values("inproc", "unix", "slcan", "cobs", "socketcan"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace hil::fwif
