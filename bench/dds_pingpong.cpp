// auv_bench_pingpong: the DDS floor of the benchmarks. Processes on the project's topic types and
// QoS profiles, and nothing else: "ping" publishes auv/state with seq k, "pong" answers auv/rudder
// with seq k, ping times the round trip. A round trip is two of the control loop's hops with no
// computation.
//
// --wakeup listener (the floor): each answer is written from inside the DataReaderListener callback,
//   the least a Fast DDS reader can do (no thread hand-off at all).
// --wakeup signal (the nodes' path): each process waits as auv_guidance, auv_mpc and auv_plant do,
//   listener -> auv::dds::Signal -> main loop -> take -> write: one thread hand-off per hop.
// --hops 3 (the loop's topology, with "relay"): ping -> auv/state -> relay -> auv/heading_ref -> pong
//   -> auv/rudder -> ping: three hops, as plant -> guidance -> MPC -> plant, without the fan-out to
//   the recorder, the MPC's copy of the state, the target topic and the computations.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/dds.hpp"
#include "auv/common/runtime.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();  // ping's last sample

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_bench_pingpong";
  p.summary = "the DDS floor of the benchmarks: a Fast DDS ping-pong between processes";
  p.usage = "auv_bench_pingpong ping|pong|relay [--wakeup listener|signal] [--hops 2|3] [options]";
  p.description =
      "Start pong (and relay with --hops 3) and ping, in any order, on one domain and QoS file.\n"
      "ping writes auv/state (profile state_writer) with seq k and waits for auv/rudder\n"
      "(rudder_reader) of seq k. pong answers it: from auv/state (state_reader), or with --hops 3 from\n"
      "auv/heading_ref (heading_ref_reader), which relay writes (heading_ref_writer) for each state.\n"
      "--wakeup listener answers inside the reader's listener (the floor); signal answers from the\n"
      "main loop woken by auv::dds::Signal, as the nodes do. After --warmup unmeasured round trips\n"
      "ping times --count of them and prints one JSON line: round trip p50/p99/max/mean [us], the\n"
      "CLOCK_MONOTONIC time of the first answer, loopback packets sent meanwhile. Then it stops the\n"
      "others (a last sample) and every process exits 0 (1 on a timeout: 60 s without a sample).";
  p.interface =
      "ping  writes auv/state (state_writer)            reads auv/rudder (rudder_reader)\n"
      "relay reads auv/state (state_reader)             writes auv/heading_ref (heading_ref_writer)\n"
      "pong  reads auv/state or auv/heading_ref (--hops 3) writes auv/rudder (rudder_writer)\n";
  p.options = auv::dds_cli_options();
  p.options.push_back({"wakeup", "W", "listener (default: answer in the listener) or signal (as the nodes)"});
  p.options.push_back({"hops", "N", "2 (ping <-> pong, default) or 3 (ping -> relay -> pong -> ping)"});
  p.options.push_back({"count", "N", "ping: measured round trips (default 2000)"});
  p.options.push_back({"warmup", "N", "ping: unmeasured round trips first (default 100)"});
  p.options.push_back({"samples", "FILE", "ping: write every round trip [ns] to FILE"});
  p.options.push_back(
      {"period-ms", "P", "ping, listener: one round trip every P ms on absolute deadlines (default 0: back to back)"});
  return p;
}

std::uint64_t lo_tx_packets() {
  std::ifstream f("/sys/class/net/lo/statistics/tx_packets");
  std::uint64_t n = 0;
  f >> n;
  return n;
}

template <typename Out, typename In>
Out answer_to(const In& s) {
  Out o;
  o.vehicle_id(s.vehicle_id());
  o.seq(s.seq());
  o.stamp(s.stamp());
  return o;
}

// A reader from the project's profile whose listener hands every valid sample to a callback, on
// Fast DDS's receive thread: no wake-up of another thread.
template <typename Msg>
class CallbackReader : private fdds::DataReaderListener {
 public:
  CallbackReader(auv::dds::Participant& p, std::function<void(const Msg&)> on_sample)
      : participant_(p), on_sample_(std::move(on_sample)) {
    reader_ = p.subscriber()->create_datareader_with_profile(p.template topic<Msg>(),
                                                             auv::dds::TopicTraits<Msg>::kReaderProfile, this);
    if (!reader_)
      throw auv::dds::DdsError("cannot create the reader of " + std::string(auv::dds::TopicTraits<Msg>::kName));
  }
  ~CallbackReader() override { participant_.subscriber()->delete_datareader(reader_); }
  int matched() const { return matched_.load(); }

 private:
  void on_data_available(fdds::DataReader* r) override {
    Msg m;
    fdds::SampleInfo info;
    while (r->take_next_sample(&m, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) on_sample_(m);
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    matched_ = s.current_count;
  }
  auv::dds::Participant& participant_;
  std::function<void(const Msg&)> on_sample_;
  fdds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
};

// Set once from any thread, waited for with a bound.
class Flag {
 public:
  void set() {
    {
      std::lock_guard<std::mutex> l(m_);
      set_ = true;
    }
    cv_.notify_all();
  }
  bool wait_for(std::chrono::milliseconds t) {
    std::unique_lock<std::mutex> l(m_);
    return cv_.wait_for(l, t, [&] { return set_; });
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool set_ = false;
};

// pong and relay: answer every In with an Out of the same seq, until the stop sample (or SIGTERM,
// or 60 s without a sample).
template <typename In, typename Out>
int answer(const auv::dds::DdsOptions& dds, const std::string& name, bool listener) {
  auv::dds::Participant participant(dds, name);
  auv::dds::Writer<Out> writer(participant);
  if (listener) {
    Flag stop;
    std::atomic<std::int64_t> last_ns{auv::monotonic_ns()};
    CallbackReader<In> reader(participant, [&](const In& s) {
      writer.write(answer_to<Out>(s));
      last_ns = auv::monotonic_ns();
      if (s.seq() == kStop) stop.set();
    });
    while (!auv::stop_requested()) {
      if (stop.wait_for(100ms)) {
        writer.wait_for_acknowledgments(2s);
        return auv::kExitOk;
      }
      if (auv::monotonic_ns() - last_ns > 60'000'000'000LL) return auv::kExitFailure;
    }
    return auv::kExitOk;
  }
  auv::dds::Signal signal;
  auv::dds::Reader<In> reader(participant, signal);
  auto idle_until = Clock::now() + 60s;
  while (!auv::stop_requested() && Clock::now() < idle_until) {
    signal.wait_until(Clock::now() + 100ms);
    while (auto s = reader.take()) {
      writer.write(answer_to<Out>(*s));
      if (s->seq() == kStop) {
        writer.wait_for_acknowledgments(2s);
        return auv::kExitOk;
      }
      idle_until = Clock::now() + 60s;
    }
  }
  return auv::stop_requested() ? auv::kExitOk : auv::kExitFailure;
}

auv::msg::VehicleState state_of(std::uint64_t seq) {
  auv::msg::VehicleState s;
  s.vehicle_id(1);
  s.seq(seq);
  s.stamp(static_cast<double>(seq));
  return s;
}

struct PingResult {
  std::vector<std::int64_t> rtt_ns;
  std::int64_t first_reply_ns = 0;
  std::uint64_t lo_packets = 0;
};

// Signal path: the main loop writes, waits on the Signal, takes the answer.
bool ping_signal(auv::dds::Participant& participant, long count, long warmup, PingResult& res) {
  auv::dds::Signal signal;
  auv::dds::Writer<auv::msg::VehicleState> writer(participant);
  auv::dds::Reader<auv::msg::RudderCommand> reader(participant, signal);
  const auto match_until = Clock::now() + 30s;
  while (!auv::stop_requested() && Clock::now() < match_until && (writer.matched() < 1 || reader.matched() < 1))
    signal.wait_until(std::min(match_until, Clock::now() + 10ms));
  if (writer.matched() < 1 || reader.matched() < 1) return false;
  std::uint64_t lo0 = 0;
  for (long k = 0; k <= warmup + count; ++k) {
    const std::uint64_t seq = k == warmup + count ? kStop : static_cast<std::uint64_t>(k);
    if (k == warmup) lo0 = lo_tx_packets();
    if (seq == kStop) res.lo_packets = lo_tx_packets() - lo0;
    const auto t0 = Clock::now();
    writer.write(state_of(seq));
    // The first answer may wait for the rest of discovery (the far writer matching our reader).
    const auto until = t0 + (k == 0 ? 30s : 5s);
    bool got = false;
    while (!got && !auv::stop_requested()) {
      while (auto c = reader.take())
        if (c->seq() == seq) got = true;
      if (got || Clock::now() >= until) break;
      signal.wait_until(until);
    }
    if (!got) return seq == kStop;  // the stop sample's answer is not needed
    const auto t1 = Clock::now();
    if (k == 0) res.first_reply_ns = auv::monotonic_ns();
    if (k >= warmup && seq != kStop)
      res.rtt_ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  return true;
}

// Listener path: the first state is written from here, every next one from the listener that
// receives the answer; this thread only waits for the end.
bool ping_listener(auv::dds::Participant& participant, long count, long warmup, PingResult& res) {
  auv::dds::Writer<auv::msg::VehicleState> writer(participant);
  const std::uint64_t total = static_cast<std::uint64_t>(warmup + count);
  std::uint64_t expected = 0;
  Clock::time_point t0;
  std::uint64_t lo0 = 0;
  Flag done;
  res.rtt_ns.reserve(static_cast<std::size_t>(count));
  CallbackReader<auv::msg::RudderCommand> reader(participant, [&](const auv::msg::RudderCommand& c) {
    if (c.seq() != expected) return;
    const auto t1 = Clock::now();
    if (expected == 0) res.first_reply_ns = auv::monotonic_ns();
    if (expected >= static_cast<std::uint64_t>(warmup))
      res.rtt_ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
    if (expected + 1 == static_cast<std::uint64_t>(warmup)) lo0 = lo_tx_packets();
    if (++expected == total) {
      res.lo_packets = lo_tx_packets() - lo0;
      done.set();
      return;
    }
    t0 = Clock::now();
    writer.write(state_of(expected));
  });
  const auto match_until = Clock::now() + 30s;
  while (!auv::stop_requested() && Clock::now() < match_until && (writer.matched() < 1 || reader.matched() < 1))
    std::this_thread::sleep_for(5ms);  // polled: the helpers' match waits are per entity
  if (writer.matched() < 1 || reader.matched() < 1) return false;
  if (warmup == 0) lo0 = lo_tx_packets();
  t0 = Clock::now();
  writer.write(state_of(0));
  // Bounded: 30 s for the first answers, then at most 5 s per round trip.
  const auto bound = 30s + std::chrono::milliseconds(5) * static_cast<long>(total);
  const bool ok = done.wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(bound));
  writer.write(state_of(kStop));
  writer.wait_for_acknowledgments(2s);
  return ok;
}

// Paced: one round trip every period on absolute deadlines (auv::PeriodicClock, as the realtime
// plant), written from this thread; the answer is timed in the listener.
bool ping_paced(auv::dds::Participant& participant, long count, long warmup, std::int64_t period_ns, PingResult& res) {
  auv::dds::Writer<auv::msg::VehicleState> writer(participant);
  std::mutex m;
  std::condition_variable cv;
  std::uint64_t expected = 0, answered = kStop;
  Clock::time_point t0;
  std::int64_t rtt = 0;
  CallbackReader<auv::msg::RudderCommand> reader(participant, [&](const auv::msg::RudderCommand& c) {
    const auto t1 = Clock::now();
    {
      std::lock_guard<std::mutex> l(m);
      if (c.seq() != expected) return;
      rtt = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
      answered = expected;
    }
    cv.notify_all();
  });
  const auto match_until = Clock::now() + 30s;
  while (!auv::stop_requested() && Clock::now() < match_until && (writer.matched() < 1 || reader.matched() < 1))
    std::this_thread::sleep_for(5ms);
  if (writer.matched() < 1 || reader.matched() < 1) return false;
  auv::PeriodicClock clock(auv::monotonic_ns(), period_ns);
  const std::uint64_t lo0 = lo_tx_packets();
  for (long k = 0; k < warmup + count && !auv::stop_requested(); ++k) {
    clock.sleep_until_tick(static_cast<std::uint64_t>(k));
    std::unique_lock<std::mutex> l(m);
    expected = static_cast<std::uint64_t>(k);
    t0 = Clock::now();
    writer.write(state_of(expected));
    // Within the period (the first answer may wait for the rest of discovery: 30 s).
    const auto bound = k == 0 ? std::chrono::nanoseconds(30s) : std::chrono::nanoseconds(period_ns);
    if (!cv.wait_for(l, bound, [&] { return answered == expected; })) return false;
    if (k == 0) res.first_reply_ns = auv::monotonic_ns();
    if (k >= warmup) res.rtt_ns.push_back(rtt);
  }
  res.lo_packets = lo_tx_packets() - lo0;
  writer.write(state_of(kStop));
  writer.wait_for_acknowledgments(2s);
  return true;
}

int ping(const auv::dds::DdsOptions& dds, bool listener, long count, long warmup, std::int64_t period_ns,
         const std::optional<std::string>& samples_file) {
  auv::dds::Participant participant(dds, "auv_bench_ping");
  PingResult res;
  const bool ok = period_ns > 0 ? ping_paced(participant, count, warmup, period_ns, res)
                  : listener    ? ping_listener(participant, count, warmup, res)
                                : ping_signal(participant, count, warmup, res);
  if (!ok || res.rtt_ns.size() != static_cast<std::size_t>(count)) {
    std::cerr << "auv_bench_pingpong: " << res.rtt_ns.size() << " of " << count
              << " round trips done (no partner matched, or an answer did not come)" << std::endl;
    return auv::kExitFailure;
  }
  if (samples_file) {
    std::ofstream f(*samples_file);
    f << "round_trip_ns\n";
    for (std::int64_t v : res.rtt_ns) f << v << "\n";
  }
  std::vector<std::int64_t> sorted = res.rtt_ns;
  std::sort(sorted.begin(), sorted.end());
  auto at = [&](double q) {
    return 1e-3 *
           static_cast<double>(
               sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())))]);
  };
  double sum = 0;
  for (std::int64_t v : sorted) sum += 1e-3 * static_cast<double>(v);
  std::printf(
      "{\"count\": %zu, \"p50_us\": %.3f, \"p99_us\": %.3f, \"max_us\": %.3f, \"mean_us\": %.3f, "
      "\"first_reply_mono_ns\": %lld, \"lo_tx_packets\": %llu}\n",
      sorted.size(), at(0.5), at(0.99), 1e-3 * static_cast<double>(sorted.back()),
      sum / static_cast<double>(sorted.size()), static_cast<long long>(res.first_reply_ns),
      static_cast<unsigned long long>(res.lo_packets));
  return auv::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const std::string role = cli.positional()[0];
  if (role != "ping" && role != "pong" && role != "relay")
    cli.usage_error("the role is ping, pong or relay, got '" + role + "'");
  const std::string wakeup = cli.value_or("wakeup", "listener");
  if (wakeup != "listener" && wakeup != "signal")
    cli.usage_error("--wakeup expects listener or signal, got '" + wakeup + "'");
  const bool listener = wakeup == "listener";
  const long hops = cli.integer_or("hops", 2, 2, 3);
  auv::dds::DdsOptions dds;
  const char* env_domain = std::getenv("AUV_DOMAIN_ID");
  dds.domain_id = static_cast<int>(cli.integer_or("domain", env_domain ? std::atol(env_domain) : 0, 0, 232));
  dds.qos_file = cli.value_or("qos", "");
  const char* env_profile = std::getenv("AUV_PARTICIPANT_PROFILE");
  dds.participant_profile =
      cli.value_or("participant-profile", env_profile && *env_profile ? env_profile : "auv_participant");
  const long count = cli.integer_or("count", 2000, 1, 100000000);
  const long warmup = cli.integer_or("warmup", 100, 0, 100000000);
  const std::int64_t period_ns = 1000000LL * cli.integer_or("period-ms", 0, 0, 60000);
  if (period_ns > 0 && !listener) cli.usage_error("--period-ms goes with --wakeup listener");
  auv::install_stop_handlers();
  try {
    using namespace auv::msg;
    if (role == "ping") return ping(dds, listener, count, warmup, period_ns, cli.value("samples"));
    if (role == "relay") return answer<VehicleState, HeadingReference>(dds, "auv_bench_relay", listener);
    if (hops == 3) return answer<HeadingReference, RudderCommand>(dds, "auv_bench_pong", listener);
    return answer<VehicleState, RudderCommand>(dds, "auv_bench_pong", listener);
  } catch (const std::exception& e) {
    std::cerr << "auv_bench_pingpong: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}
