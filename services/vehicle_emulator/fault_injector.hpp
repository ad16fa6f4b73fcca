// The emulator's fault injection as it runs on the link (--attack, --flood): what fault_injection.hpp
// decides, sent at its tick, and the flood's thread, paced on the monotonic clock, stopped by itself.
#pragma once

#include <cstdint>
#include <deque>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "fault_injection.hpp"
#include "link_transport.hpp"

namespace auv::emulator {

class FaultInjector {
 public:
  // send: sends lines on the vehicle's link (counting failures); program: for the log lines.
  // record_path: --record-lines ("" for none); replay: the lines of --replay-lines.
  FaultInjector(std::vector<Attack> attacks, std::optional<FloodSpec> flood, link::Transport& transport,
                link::Authenticator* auth, std::string program, const std::string& record_path = "",
                std::optional<RecordedLines> replay = std::nullopt);
  ~FaultInjector();  // joins the flood's thread (bounded: the flood stops by itself or on SIGTERM)
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  // The vehicle's navigation of tick k as it goes out: 500 m off with a glitch at k.
  link::NavSentence navigation(std::uint64_t k, link::NavSentence nav) const;
  // The demand the vehicle flies at tick k (a hijack at k: the forger's).
  double demand(std::uint64_t k, double delta_rad) const { return hijacked_demand(attacks_, k, delta_rad); }
  // After the vehicle's own lines of tick k went out: the attacks of tick k, the flood from its tick.
  void after_tick(std::uint64_t k, const link::NavSentence& true_nav, const std::string& lines,
                  const std::function<void(const std::string&)>& send);
  void join();

  // --record-lines: every distinct line the vehicle sends (sent) or takes from the bridge (a valid
  // sentence) in this phase (kHelloPhase or the tick in hand) goes to the file. lines: CR LF terminated.
  void record(const std::string& phase, bool sent, const std::string& lines);
  // --replay-lines: the recorded lines of another run for this phase, each phase once. replay_sent:
  // to send to the bridge (before the vehicle's own lines of the phase, as an attacker who knows
  // the schedule would); replay_received: to take as if they came from the bridge first.
  std::string replay_sent(const std::string& phase);
  std::string replay_received(const std::string& phase);
  // The recorded hello lines once more (once): after this run's session is settled.
  std::string replay_hello_again();
  // The key the attacks' tagged lines are made with: the session's, once the handshake has run.
  void set_auth(link::Authenticator* auth) { auth_ = auth; }

 private:
  void run_flood(FloodSpec spec);

  std::vector<Attack> attacks_;
  std::optional<FloodSpec> flood_;
  link::Transport& transport_;
  link::Authenticator* auth_;
  std::string program_;
  link::Authenticator other_key_;       // a key that is not the link's (bad tags)
  std::deque<std::string> sent_lines_;  // the vehicle's lines of the last ticks (replay)
  std::ofstream record_;
  std::set<std::string> recorded_;  // entries written
  std::optional<RecordedLines> replay_;
  std::set<std::string> replayed_;  // "tx phase" / "rx phase" done
  std::string replay_once(const std::string& key, bool received, const std::string& phase, const std::string& what);
  std::thread flooder_;
};

}  // namespace auv::emulator
