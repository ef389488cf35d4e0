#include "firmware_iface/transport.hpp"

#include "common/error.hpp"
#include "firmware_iface/cobs_transport.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/slcan_transport.hpp"
#include "firmware_iface/socketcan_transport.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::fwif {

std::unique_ptr<Transport> openTransport(std::string_view text, InprocHub* hub) {
  const LinkUrl url = LinkUrl::parse(text);
  if (url.scheme == "unix") {
    url.allowOnly({"connect_timeout_ms", "send_timeout_ms", "spin_us"});
    auto t = UnixTransport::connect(url.target, std::chrono::milliseconds(url.number("connect_timeout_ms", 5000, 0, 600000)),
                                    std::chrono::milliseconds(url.number("send_timeout_ms", 1000, 1, 600000)));
    t->setSpin(std::chrono::microseconds(url.number("spin_us", 0, 0, 1000000)));
    return t;
  }
  if (url.scheme == "socketcan") return std::make_unique<SocketCanTransport>(url);
  if (url.scheme == "slcan") return std::make_unique<SlcanTransport>(url);
  if (url.scheme == "cobs") return std::make_unique<CobsTransport>(url);
  if (url.scheme == "inproc") {
    url.allowOnly({});
    if (hub == nullptr) throw ConfigError("link", "'" + url.text + "': inproc links exist only inside a bench run");
    return hub->open(url.target);
  }
  throw ConfigError("link", "'" + url.text + "': unknown scheme '" + url.scheme +
                                "' (expected unix, socketcan, slcan, cobs or inproc)");
}

}  // namespace hil::fwif
