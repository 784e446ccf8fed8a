#include "afford_lifecycle/bond.hpp"

#include <random>
#include <sstream>

#include "afford_lifecycle/lifecycle_types.hpp"

namespace afford::lifecycle {

namespace {
// A random UUID-shaped instance id, as bond_core makes one per Bond.
std::string make_instance_id() {
  std::random_device rd;
  std::mt19937_64 gen((static_cast<uint64_t>(rd()) << 32) ^ rd());
  std::ostringstream os;
  os << std::hex;
  const int groups[] = {8, 4, 4, 4, 12};
  for (int g = 0; g < 5; ++g) {
    if (g) os << '-';
    for (int i = 0; i < groups[g]; ++i) os << (gen() & 0xF);
  }
  return os.str();
}
}  // namespace

Bond::Bond(runtime::Node& node, const std::string& topic, const std::string& id, Options options,
           std::function<void()> on_broken)
    : id_(id), instance_id_(make_instance_id()), options_(options), on_broken_(std::move(on_broken)) {
  auto pub = node.create_publisher<bond::msg::Status>(topic, runtime::QoS(10));
  runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto sub = node.create_subscription<bond::msg::Status>(
      topic, runtime::QoS(10),
      [this](const bond::msg::Status& s) { on_status(s); },
      so);
  publish_ = [this, p = pub.get()](bool active) {
    bond::msg::Status s;
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
    s.header().stamp().sec(static_cast<int32_t>(ns / 1000000000));
    s.header().stamp().nanosec(static_cast<uint32_t>(ns % 1000000000));
    s.id(id_);
    s.instance_id(instance_id_);
    s.active(active);
    s.heartbeat_timeout(static_cast<float>(options_.heartbeat_timeout.count()));
    s.heartbeat_period(static_cast<float>(options_.heartbeat_period.count()));
    p->publish(s);
  };
  pub_ = pub;
  sub_ = sub;
  thread_ = std::thread([this] { loop(); });
}

Bond::~Bond() {
  stop(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  sub_.reset();  // the subscription's destructor detaches the listener
}

void Bond::start() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    formed_ = false;
    broken_ = false;
    reported_ = false;
    running_ = true;
  }
  cv_.notify_all();
}

void Bond::stop(bool say_goodbye) {
  bool was;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    was = running_.exchange(false);
  }
  if (was && say_goodbye && !broken_) beat(false);  // tell the peer we are leaving on purpose
}

void Bond::on_status(const bond::msg::Status& s) {
  if (!running_ || s.id() != id_ || s.instance_id() == instance_id_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!s.active()) {
    if (formed_) broken_ = true;  // the peer ended the bond
  } else {
    last_heard_ = std::chrono::steady_clock::now();
    // Answer a new peer at once rather than at our next period: the other side's
    // wait_until_formed() then returns after one round trip.
    if (!formed_) beat_now_ = true;
    formed_ = true;
  }
  cv_.notify_all();
}

void Bond::beat(bool active) { publish_(active); }

bool Bond::wait_until_formed(std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, timeout, [this] { return formed_.load() || stop_.load() || !running_; }) && formed_;
}

std::chrono::milliseconds Bond::silence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!formed_) return std::chrono::milliseconds(0);
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               last_heard_);
}

void Bond::loop() {
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(options_.heartbeat_period);
  const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(options_.heartbeat_timeout);
  auto next = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!running_) {
      cv_.wait(lock, [this] { return stop_.load() || running_.load(); });
      next = std::chrono::steady_clock::now();
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= next || beat_now_) {
      beat_now_ = false;
      lock.unlock();
      beat(true);
      lock.lock();
      next = now + period;
    }
    if (formed_ && !broken_ && now - last_heard_ > timeout) broken_ = true;
    if (broken_ && !reported_) {
      reported_ = true;
      lock.unlock();
      if (on_broken_) on_broken_();
      lock.lock();
    }
    // Wake often enough to notice a timeout within a few ms of it.
    cv_.wait_until(lock, std::min(next, std::chrono::steady_clock::now() + std::chrono::milliseconds(20)),
                   [this] { return stop_.load() || !running_ || beat_now_; });
  }
}

}  // namespace afford::lifecycle
