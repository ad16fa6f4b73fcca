// auv_bridge at message level: the tick state machine between the vehicle's sentences and the DDS
// topics, with the plant's rudder failsafe, the link-silence failsafe and the sequence window.
// Time comes in as an argument (monotonic seconds): no clock, no I/O, no DDS, so every rule is
// unit-tested.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"
#include "auv_msgs/auv_msgs.h"
#include "link_handshake.hpp"
#include "plant_core.hpp"
#include "plant_logic.hpp"
#include "plausibility.hpp"
#include "vehicle_protocol.hpp"
#include "vehicle_ticks.hpp"

namespace auv::bridge {

// What the node must do after a call: publish, send, log.
struct Actions {
  std::optional<msg::VehicleState> state;      // write on auv/state
  std::optional<msg::TargetContact> contact;   // write on auv/target
  std::optional<link::DemandSentence> demand;  // send to the vehicle
  bool rudder_missed = false;                  // no rudder command for the tick in time: failsafe decision sent
  bool rejected_command = false;               // a rudder command of this tick was NaN, inf or beyond 90 deg
  // Sequence rules (docs/vehicle-protocol.md, "Sequence window"): the sentence was dropped.
  bool past_seq = false;          // of a tick before the one in hand
  bool future_seq = false;        // beyond the window ahead of the tick in hand, or beyond the mission
  bool repeated_seq = false;      // a $PAUVS of the tick in hand, which has its contact already
  std::uint64_t dropped_seq = 0;  // the seq of the sentence dropped by a sequence rule
  // A $PAUVN the vehicle cannot have reached from the previous state: published flagged
  // STATUS_IMPLAUSIBLE (once per seq, once a tick has been taken), not taken as the tick's state.
  std::optional<link::Implausibility> implausible;
  bool unexpected_sentence = false;  // a sentence the vehicle does not send (a $PAUVR): dropped
  bool link_lost = false;            // the link just went silent
  bool link_restored = false;        // the vehicle speaks again
  bool second_writer = false;        // a command from a second writer of auv/rudder: not applied
  // The vehicle's rudder in a new tick's $PAUVN is not one the demands sent could give (between
  // the last rudder and the last two demands): it flies demands this bridge did not send.
  std::optional<std::string> rudder_mismatch;
  // The handshake (a link with a key): the answer to a hello, to send tagged under the link's key;
  // a hello of another run once the session is settled (not answered), first_foreign when its nonce
  // is new to this run; refused_tags: sentences refused for their tag, newly counted (said at most
  // every kRefusedTagsNotePeriodS).
  std::optional<link::HelloAnswerSentence> hello_answer;
  std::optional<link::Nonce> foreign_hello;
  bool first_foreign = false;
  std::uint64_t refused_tags = 0;
};

// How often the bridge says (on auv/event) that sentences were refused for their tag.
constexpr double kRefusedTagsNotePeriodS = 10.0;

// How far the vehicle's reported rudder may lie outside what the bridge's demands could give: its
// sensor's noise, not a forger's demand (those are tens of degrees off).
constexpr double kRudderMismatchToleranceDeg = 0.5;

struct BridgeParams {
  double sample_period_s = 0.5;
  std::uint64_t ticks = 0;
  std::uint32_t vehicle_id = 1;
  bool realtime = false;
  double rudder_deadline_s = 0.75;  // the rudder reader's QoS deadline
  double silence_timeout_s = 1.5;
  double demand_lead_s = 0.02;
  double resend_period_s = 0.25;  // lockstep: state(k) re-sent while rudder(k) is awaited, as auv_plant
  // A sentence is taken for the tick in hand + 1 .. + seq_window_ahead (realtime: plus the ticks
  // the bridge's clock has seen pass since the tick in hand began); anything further is future_seq.
  std::uint64_t seq_window_ahead = 3;
  double min_demand_resend_s = 0.1;  // a repeated $PAUVN re-sends the demand at most this often
  double startup_timeout_s = 30;     // the vehicle must speak within this of the first liveness()
  double stall_timeout_s = 30;       // lockstep: the longest a tick waits for its command
  link::PlausibilityLimits plausibility;
};
BridgeParams bridge_params(const MissionConfig& mission, double rudder_deadline_s, double silence_timeout_s,
                           double demand_lead_s);

class BridgeLogic {
 public:
  explicit BridgeLogic(const BridgeParams& p);

  // A valid sentence from the vehicle, received at now_s.
  Actions on_sentence(const link::Sentence& s, double now_s);
  // A hello ($PAUVH) of a link with a key, as the pump's handshake took it: answered (at most every
  // min_demand_resend_s for one nonce), or counted and said as another run's. Never a sign of
  // life: a recorded hello is as easy to replay as any line.
  Actions on_hello(const link::HelloOutcome& h, double now_s);
  // The session settled (the vehicle's nonce); for the summary.
  void session_started(const link::Nonce& vehicle_nonce, const link::Nonce& bridge_nonce);
  // The link's count of sentences refused for their tag (bad_tag) so far: a rise is said at most
  // every kRefusedTagsNotePeriodS (a recording of another run, a forger with another key).
  Actions on_refused_tags(std::uint64_t bad_tags, double now_s);
  // A sample of auv/rudder.
  // writer: which DDS writer it came from (dds::writer_id); see plant::CommandSource.
  Actions on_rudder(const msg::RudderCommand& cmd, std::uint64_t writer = 1);
  // The commanding writer is gone (liveliness lost, unmatched): the next to answer takes over.
  void release_writer() { source_.release(); }
  std::optional<std::uint64_t> commanding_writer() const { return source_.locked(); }
  std::uint64_t second_writer_commands() const { return second_writer_; }
  // The commanding writer gone (live false): released and said; the next to answer takes over.
  std::optional<Note> check_commanding_writer(bool live);
  // Deadlines: the realtime rudder deadline, the lockstep re-send, the link silence.
  Actions on_time(double now_s);
  // When on_time next has something to do (monotonic seconds); +inf when nothing is pending.
  double next_event_s() const;

  bool heard_vehicle() const { return tick_.has_value(); }
  // Guidance marks the mission complete at tick seq (auv/heading_ref mission_complete): the flight
  // ends once that tick is answered (at once when the bridge is past it); the earliest mark wins.
  void complete_at(std::uint64_t seq);
  // The mission's last tick (of the file, or the one guidance marked complete) is answered.
  bool done() const { return done_; }
  std::optional<std::uint64_t> completed_at() const { return complete_at_; }
  // Since when (monotonic s) the tick in hand has waited for its rudder command; nullopt when it
  // has its demand, or there is none in hand.
  std::optional<double> waiting_since_s() const {
    if (!tick_ || demand_ || done_) return std::nullopt;
    return nav_time_s_;
  }
  bool link_lost() const { return link_lost_; }
  std::uint64_t tick() const { return tick_.value_or(0); }
  std::uint64_t ticks_answered() const { return answered_count_; }
  std::uint64_t failsafe_ticks() const { return failsafe_ticks_; }
  std::uint64_t missed_ticks() const { return missed_ticks_; }
  std::uint64_t rejected_commands() const { return rejected_; }
  std::uint64_t past_seq_sentences() const { return past_seq_; }
  std::uint64_t future_seq_sentences() const { return future_seq_; }
  std::uint64_t repeated_seq_sentences() const { return repeated_seq_; }
  std::uint64_t repeated_navigation() const { return repeated_nav_; }  // $PAUVN of the tick in hand again
  std::uint64_t demand_resends() const { return demand_resends_; }     // demands sent again for those
  std::uint64_t implausible_states() const { return implausible_; }    // $PAUVN flagged STATUS_IMPLAUSIBLE
  std::uint64_t unexpected_sentences() const { return unexpected_; }
  std::uint64_t hellos() const { return hellos_; }                  // $PAUVH taken (with a key)
  std::uint64_t foreign_hellos() const { return foreign_hellos_; }  // of another run, not answered
  std::uint64_t link_lost_events() const { return link_lost_events_; }
  std::uint64_t rudder_mismatches() const { return rudder_mismatches_; }  // ticks whose rudder no demand gave

  // The vehicle side's liveness, as auv_plant's (VehicleTicks): the vehicle must speak within the
  // start-up timeout of the first call; a lockstep tick waits for its command at most the stall
  // timeout, said each second. An abort among the notes ends the mission. link: the transport, for
  // the start-up's reason; links: the loop's endpoints, for the waiting and stall reports.
  Notes liveness(double now_s, const std::string& link, const std::function<std::string()>& links);

  // What a person should hear of a call's actions: a missed rudder deadline, a rejected command, a
  // sentence dropped by a sequence rule, an implausible state, an unexpected sentence, the link lost
  // or restored. The drops a flood can cause by the thousand are log_only(): stderr, rate-limited.
  Notes notes(const Actions& a) const;
  static bool log_only(const Note& n);
  std::uint64_t count_of(const Note& n) const;  // the counter a note counts under (its code)
  // The line that says the flight is over: "mission complete at tick 40 (guidance), 41 ticks answered".
  std::string done_text() const;
  // The logic's counters on auv/counters (metrics.json processes.auv_bridge), and the exit
  // summary's lines (each "program: ..."), with the link's drops (dropped: their count and classes).
  Counters counters() const;
  std::string summary(const std::string& program, std::uint64_t send_failures, std::uint64_t dropped,
                      const std::string& dropped_classes) const;

 private:
  enum class SeqClass { kPast, kCurrent, kAhead, kFuture };
  SeqClass classify(std::uint64_t seq, double now_s) const;
  void hear(double now_s, Actions& a);
  void start_tick(const link::NavSentence& n, double now_s, Actions& a);
  // The decision for the tick in hand; received/cmd_seq/writer: the command it was made from.
  void answer(const plant::RudderFailsafe::Decision& d, Actions& a, bool received = false, std::uint64_t cmd_seq = 0,
              std::uint64_t writer = 0);
  std::uint32_t state_bits() const;  // the bridge's status bits of the moment
  msg::VehicleState state_now() const;
  msg::TargetContact contact_now() const;

  BridgeParams p_;
  plant::RudderFailsafe failsafe_;
  plant::CommandSource source_;        // one writer of auv/rudder commands the vehicle (as auv_plant)
  plant::AppliedCommand applied_;      // what flies over the tick in hand's period (its answer)
  plant::AppliedCommand flown_;        // what flew over the period before the tick in hand (in its state)
  std::optional<std::uint64_t> tick_;  // seq of the tick in hand (none before the vehicle spoke)
  link::NavSentence nav_{};
  std::optional<link::ContactSentence> contact_;         // of the tick in hand
  std::optional<link::ContactSentence> early_contact_;   // of a later tick, came before its nav
  std::optional<link::DemandSentence> demand_;           // the answer of the tick in hand, once sent
  std::optional<link::DemandSentence> previous_demand_;  // the answer of the tick before it
  // The state the next one must be reachable from: the last accepted, none at the start or after
  // a lost link (so a vehicle whose navigation really jumped is taken again after the silence).
  std::optional<link::NavSentence> reference_;
  // What is left of the navigation fix allowance at the reference (plausibility.hpp): spent by
  // each state taken off its dead-reckoned track, refilled over time, full again without a reference.
  double jump_budget_m_ = 0;
  double reference_dt_s(const link::NavSentence& n) const;  // from the reference to n
  double jump_budget_at(const link::NavSentence& n) const;  // the allowance n may spend
  std::set<std::uint64_t> flagged_;  // seqs published flagged implausible (each once), ahead of the tick
  bool bridge_failsafe_ = false;     // the last decision was the failsafe: flag in the next state
  bool link_lost_ = false;
  bool done_ = false;
  std::optional<std::uint64_t> complete_at_;  // guidance's mark
  std::optional<double> started_s_;           // the first liveness()
  plant::AnswerWait wait_;
  double nav_time_s_ = 0, last_heard_s_ = 0, resend_at_s_ = 0;
  double demand_resent_s_ = -1e300;  // when a repeated $PAUVN last got the demand again
  std::uint64_t answered_count_ = 0, failsafe_ticks_ = 0, missed_ticks_ = 0, rejected_ = 0, past_seq_ = 0,
                future_seq_ = 0, repeated_seq_ = 0, repeated_nav_ = 0, second_writer_ = 0, demand_resends_ = 0,
                implausible_ = 0, unexpected_ = 0, link_lost_events_ = 0, rudder_mismatches_ = 0;
  // The handshake: hellos taken, those of another run, the nonces said already (bounded), when each
  // nonce was last answered, the session's nonces, the refused tags said.
  std::uint64_t hellos_ = 0, foreign_hellos_ = 0, hello_answers_ = 0, refused_tags_said_ = 0;
  std::set<link::Nonce> foreign_said_;
  std::map<link::Nonce, double> answered_at_s_;
  std::optional<link::Nonce> session_vehicle_nonce_, session_bridge_nonce_;
  double refused_tags_said_s_ = -1e300;
  // The rudder_mismatch of a new tick n after tick nav_ (the tick in hand), "" when it fits.
  std::string rudder_mismatch_of(const link::NavSentence& n) const;
};

// Sentence <-> message, field for field (docs/vehicle-protocol.md).
msg::VehicleState to_state(const link::NavSentence& n, std::uint32_t vehicle_id, std::uint32_t extra_status);
msg::TargetContact to_contact(const link::ContactSentence& c, std::uint32_t vehicle_id);
link::NavSentence to_nav(const msg::VehicleState& s);
link::ContactSentence to_sentence(const msg::TargetContact& c);
// The demand as the command the vehicle applies: exactly the bridge's decision, so failsafe stays
// false here (the bridge already made the hold/neutral decision; the vehicle must not make it twice).
msg::RudderCommand to_command(const link::DemandSentence& d, std::uint32_t vehicle_id);

}  // namespace auv::bridge
