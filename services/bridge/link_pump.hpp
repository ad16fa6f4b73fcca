// The receiving side of auv_bridge's link: a thread that reads the transport, assembles, parses and
// (with a key) authenticates lines, counts and logs what it drops, and hands only well-formed,
// authenticated sentences to the bridge's main loop. Junk is counted where it is read and never
// queued, so however much of it arrives it cannot crowd out the vehicle's sentences.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

#include "auv/common/note.hpp"
#include "line_assembler.hpp"
#include "link_handshake.hpp"
#include "link_transport.hpp"

namespace auv::link {

struct Input {
  Sentence sentence;
  double time_s;                      // monotonic seconds when its datagram (or bytes) arrived
  std::optional<HelloOutcome> hello;  // a hello ($PAUVH) on a link with a key: what the handshake made of it
};

// The hand-over between the pump and the main loop: valid sentences only, bounded, with lines that
// are byte for byte already waiting dropped (a replay or a repeat says nothing new), and when full
// the oldest dropped for the newest. No locking, no clock: LinkPump holds it under its mutex.
class SentenceQueue {
 public:
  explicit SentenceQueue(std::size_t capacity = 1024) : capacity_(capacity) {}
  void push(Sentence s, std::string line, double time_s, std::optional<HelloOutcome> hello = std::nullopt);
  std::vector<Input> take();  // everything waiting, oldest first
  std::size_t size() const { return queue_.size(); }
  std::uint64_t duplicates() const { return duplicates_; }  // lines dropped as already waiting
  std::uint64_t overflowed() const { return overflowed_; }  // sentences dropped for a newer one on a full queue

 private:
  struct Entry {
    Input input;
    std::string line;
  };
  std::size_t capacity_;
  std::deque<Entry> queue_;
  std::unordered_set<std::string> waiting_;  // the lines in queue_
  std::uint64_t duplicates_ = 0, overflowed_ = 0;
};

// Reads on its own thread from construction to destruction, in batches: once data is there it
// reads everything waiting, hands it over, then pauses 1 ms before it waits again. The counters can
// be read at any time.
class LinkPump {
 public:
  // key: the link's key or null. notify: called (from the pump's thread) when sentences wait.
  // With a key the pump runs the bridge's end of the handshake (BridgeHandshake) with bridge_nonce
  // (default: a fresh random one): hellos come out with their outcome, and only tick sentences
  // tagged under the session's key get through.
  LinkPump(Transport& transport, std::size_t max_line_length, const LinkKey* key, std::function<void()> notify,
           std::string program, std::optional<Nonce> bridge_nonce = std::nullopt);
  ~LinkPump();
  LinkPump(const LinkPump&) = delete;
  LinkPump& operator=(const LinkPump&) = delete;

  std::vector<Input> take();
  std::string take_error();  // the last transport error since the previous call, or ""
  // The handshake (a link with a key): the session's key and vehicle nonce once a tick sentence
  // settled it (before that sentence is taken), and this run's bridge nonce.
  std::optional<LinkKey> session_key() const;
  std::optional<Nonce> session_vehicle_nonce() const;
  std::optional<Nonce> bridge_nonce() const;

  ErrorCounts dropped() const;                            // lines dropped by the reader, per class
  std::uint64_t datagrams() const { return datagrams_; }  // reads (UDP: datagrams) taken from the transport
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t sentences() const { return sentences_; }              // well-formed (and authenticated) sentences
  std::uint64_t tags_unchecked() const { return tags_unchecked_; }    // tagged sentences on a link without a key
  std::uint64_t duplicates() const;                                   // SentenceQueue::duplicates
  std::uint64_t overflowed() const;                                   // SentenceQueue::overflowed
  std::uint64_t log_lines_suppressed() const { return suppressed_; }  // drops not logged (rate limit)
  // The pump's counters on auv/counters (one per drop class) and the exit summary's lines.
  Counters counters() const;
  std::string summary() const;

 private:
  void run();
  bool absorb(const ReadResult& r);
  void log_drop(const Received& r, std::chrono::steady_clock::time_point now);

  Transport& transport_;
  std::unique_ptr<BridgeHandshake> handshake_;  // with a key; used on the pump's thread only
  SentenceReader reader_;
  std::function<void()> notify_;
  std::string program_;
  mutable std::mutex mutex_;  // queue_, error_, dropped_
  SentenceQueue queue_;
  ErrorCounts dropped_;
  std::string error_;
  std::optional<LinkKey> session_key_;  // handshake_'s, once settled
  std::optional<Nonce> session_nonce_;
  // Per class: when a drop of it was last logged. One line per class every 2 s at most.
  // + tags unchecked, + kernel drops
  std::array<std::chrono::steady_clock::time_point, kParseErrorCount + 2> last_logged_{};
  std::uint64_t tags_logged_ = 0, kernel_drops_logged_ = 0;
  std::atomic<std::uint64_t> datagrams_{0}, bytes_{0}, sentences_{0}, tags_unchecked_{0}, suppressed_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts once everything it uses exists
};

// LinkPump's single-threaded sibling, for the vehicle's end of the link (the emulator): one read
// of at most wait, every line in it parsed. A transport error is put in *error.
std::vector<Received> read_sentences(Transport& transport, SentenceReader& reader, std::chrono::milliseconds wait,
                                     std::string* error);

}  // namespace auv::link
