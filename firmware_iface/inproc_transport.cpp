#include "firmware_iface/inproc_transport.hpp"

namespace hil::fwif {

struct InprocHub::Link {
  std::mutex mu;
  std::condition_variable ready;
  std::deque<CanFrame> queue[2];  // queue[i]: frames waiting for end i
  bool open[2] = {false, false};
  int opened = 0;
};

namespace {

class InprocEnd final : public Transport {
 public:
  InprocEnd(std::shared_ptr<InprocHub::Link> link, int side, std::string url)
      : link_(std::move(link)), side_(side), url_(std::move(url)) {}
  ~InprocEnd() override {
    std::lock_guard lock(link_->mu);
    link_->open[side_] = false;
    link_->ready.notify_all();
  }

  IoStatus send(const CanFrame& frame) override {
    std::lock_guard lock(link_->mu);
    if (!sendable(frame)) {
      ++stats_.send_failures;
      return IoStatus::Error;
    }
    if (!link_->open[1 - side_] && link_->opened == 2) {
      ++stats_.send_failures;
      return IoStatus::Closed;
    }
    link_->queue[1 - side_].push_back(frame);
    ++stats_.sent;
    link_->ready.notify_all();
    return IoStatus::Ok;
  }

  Received receive(std::chrono::microseconds timeout) override {
    std::unique_lock lock(link_->mu);
    auto& q = link_->queue[side_];
    const auto ready = [&] { return !q.empty() || (link_->opened == 2 && !link_->open[1 - side_]); };
    // A poll must not wait: a zero-timeout futex wait still sleeps out the timer slack (~50 µs).
    const bool arrived = timeout.count() <= 0 ? ready() : link_->ready.wait_for(lock, timeout, ready);
    if (!q.empty()) {
      Received r{IoStatus::Ok, q.front(), 0};
      q.pop_front();
      ++stats_.received;
      return r;
    }
    return {arrived ? IoStatus::Closed : IoStatus::Timeout, {}, 0};
  }

  const std::string& url() const override { return url_; }
  const TransportStats& stats() const override { return stats_; }

 private:
  std::shared_ptr<InprocHub::Link> link_;
  int side_;
  std::string url_;
  TransportStats stats_;
};

}  // namespace

std::unique_ptr<Transport> InprocHub::open(const std::string& name) {
  std::lock_guard lock(mu_);
  auto& link = links_[name];
  if (!link) link = std::make_shared<Link>();
  std::lock_guard link_lock(link->mu);
  if (link->opened == 2) throw TransportError("inproc://" + name + ": both ends are already open");
  const int side = link->opened++;
  link->open[side] = true;
  return std::make_unique<InprocEnd>(link, side, "inproc://" + name);
}

}  // namespace hil::fwif
