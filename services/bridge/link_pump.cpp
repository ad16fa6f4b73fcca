#include "link_pump.hpp"

#include <iostream>

#include "auv/common/runtime.hpp"

namespace auv::link {
namespace {

using namespace std::chrono_literals;
constexpr auto kLogInterval = 2s;
// After reading everything waiting, the pump pauses this long: a flood is then read a millisecond's
// worth at a time (at most 1000 wake-ups of this thread and of the main loop per second instead of
// one per datagram), at the cost of at most this much latency on a sentence (T is 500 ms).
constexpr auto kCoalesce = 1ms;

}  // namespace

void SentenceQueue::push(Sentence s, std::string line, double time_s, std::optional<HelloOutcome> hello) {
  if (waiting_.count(line)) {
    ++duplicates_;
    return;
  }
  if (queue_.size() >= capacity_) {
    waiting_.erase(queue_.front().line);
    queue_.pop_front();
    ++overflowed_;
  }
  waiting_.insert(line);
  queue_.push_back({{std::move(s), time_s, std::move(hello)}, std::move(line)});
}

std::vector<Input> SentenceQueue::take() {
  std::vector<Input> out;
  out.reserve(queue_.size());
  for (auto& e : queue_) out.push_back(std::move(e.input));
  queue_.clear();
  waiting_.clear();
  return out;
}

LinkPump::LinkPump(Transport& transport, std::size_t max_line_length, const LinkKey* key, std::function<void()> notify,
                   std::string program, std::optional<Nonce> bridge_nonce)
    : transport_(transport),
      handshake_(key ? std::make_unique<BridgeHandshake>(*key, bridge_nonce ? *bridge_nonce : random_nonce())
                     : nullptr),
      reader_(handshake_ ? SentenceReader(max_line_length, *handshake_) : SentenceReader(max_line_length)),
      notify_(std::move(notify)),
      program_(std::move(program)),
      thread_([this] { run(); }) {}

LinkPump::~LinkPump() {
  stop_ = true;
  thread_.join();
}

std::vector<Input> LinkPump::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.take();
}

std::optional<LinkKey> LinkPump::session_key() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return session_key_;
}

std::optional<Nonce> LinkPump::session_vehicle_nonce() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return session_nonce_;
}

std::optional<Nonce> LinkPump::bridge_nonce() const {
  if (!handshake_) return std::nullopt;
  return handshake_->bridge_nonce();  // set at construction, never changed
}

std::string LinkPump::take_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string e;
  e.swap(error_);
  return e;
}

ErrorCounts LinkPump::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::uint64_t LinkPump::duplicates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.duplicates();
}

std::uint64_t LinkPump::overflowed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.overflowed();
}

// The text of a drop is built only when it is logged: under a flood that is once per class every 2 s.
void LinkPump::log_drop(const Received& r, std::chrono::steady_clock::time_point now) {
  auto& last = last_logged_[static_cast<std::size_t>(r.error)];
  if (last.time_since_epoch().count() != 0 && now - last < kLogInterval) {
    ++suppressed_;
    return;
  }
  last = now;
  std::uint64_t so_far = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    so_far = dropped_[r.error];
  }
  // One write per line, so the main thread's log lines do not cut into it.
  std::cerr << (program_ + ": dropped a line from the vehicle (" + to_string(r.error) + "): " + r.detail + " (" +
                std::to_string(so_far) + " so far)\n")
            << std::flush;
}

// Takes one read's lines: valid sentences queued, the rest counted (and logged, rate-limited).
// Returns whether a sentence was queued.
bool LinkPump::absorb(const ReadResult& r) {
  const double t = monotonic_s();
  const auto now = std::chrono::steady_clock::now();
  bool queued = false;
  bytes_ += r.bytes.size();
  for_each_chunk(r, [&](std::string_view chunk, bool packet_end) {
    ++datagrams_;
    std::vector<Received> got = reader_.feed(chunk, packet_end);
    std::vector<const Received*> drops;
    std::vector<std::optional<HelloOutcome>> hellos(got.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      const auto* h = got[i].sentence ? std::get_if<HelloSentence>(&*got[i].sentence) : nullptr;
      if (h && handshake_) hellos[i] = handshake_->on_hello(*h);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The session, as soon as a tick sentence settled it: before that sentence is handed over.
      if (handshake_ && handshake_->established() && !session_key_) {
        session_key_ = handshake_->session_key();
        session_nonce_ = handshake_->vehicle_nonce();
      }
      for (std::size_t i = 0; i < got.size(); ++i) {
        auto& g = got[i];
        if (g.sentence) {
          ++sentences_;
          if (g.tagged && !reader_.authenticates()) ++tags_unchecked_;
          queue_.push(std::move(*g.sentence), std::move(g.line), t, std::move(hellos[i]));
          queued = true;
        } else {
          dropped_.add(g.error);
          drops.push_back(&g);
        }
      }
    }
    for (const Received* d : drops) log_drop(*d, now);
  });
  if (tags_unchecked_ > tags_logged_) {
    auto& last = last_logged_[kParseErrorCount];
    if (last.time_since_epoch().count() == 0 || now - last >= kLogInterval) {
      last = now;
      tags_logged_ = tags_unchecked_;
      std::cerr << (program_ + ": the vehicle tags its sentences but this link has no key: tags not checked (" +
                    std::to_string(tags_unchecked_) + " so far)\n")
                << std::flush;
    }
  }
  const std::uint64_t kernel_drops = transport_.kernel_drops();
  if (kernel_drops > kernel_drops_logged_) {
    auto& last = last_logged_[kParseErrorCount + 1];
    if (last.time_since_epoch().count() == 0 || now - last >= kLogInterval) {
      last = now;
      kernel_drops_logged_ = kernel_drops;
      std::cerr << (program_ +
                    ": the kernel dropped datagrams of the link before they were read (receive buffer full: " +
                    std::to_string(kernel_drops) + " so far)\n")
                << std::flush;
    }
  }
  return queued;
}

void LinkPump::run() {
  while (!stop_) {
    // Wait for data; then read everything waiting without waiting again; hand it over; pause.
    ReadResult r = transport_.receive(100ms);
    bool queued = false, read = false;
    while (r.status == ReadResult::Status::kData) {
      read = true;
      queued = absorb(r) || queued;
      if (stop_) break;
      r = transport_.receive(0ms);
    }
    if (r.status == ReadResult::Status::kError) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = r.error;
    }
    if (queued) notify_();
    if (read || r.status == ReadResult::Status::kError) std::this_thread::sleep_for(kCoalesce);
  }
}

Counters LinkPump::counters() const {
  const ErrorCounts d = dropped();
  Counters c{{"link_datagrams", datagrams()},
             {"link_sentences", sentences()},
             {"link_duplicates", duplicates()},
             {"link_overflowed", overflowed()},
             {"link_kernel_dropped", transport_.kernel_drops()},
             {"dropped_lines", d.total()}};
  for (std::size_t i = 0; i < kParseErrorCount; ++i)
    c.emplace_back(std::string("dropped_") + to_string(static_cast<ParseError>(i)), d.by_class[i]);
  return c;
}

std::string LinkPump::summary() const {
  const auto n = [](std::uint64_t v) { return std::to_string(v); };
  return program_ + ": link input: " + n(datagrams()) + " datagrams, " + n(bytes()) + " bytes, " + n(sentences()) +
         " sentences, " + n(duplicates()) + " duplicates, " + n(overflowed()) + " overflowed, " +
         n(transport_.kernel_drops()) + " dropped by the kernel (receive buffer full), " + n(tags_unchecked()) +
         " tags unchecked, " + n(log_lines_suppressed()) + " drop log lines suppressed\n";
}

std::vector<Received> read_sentences(Transport& transport, SentenceReader& reader, std::chrono::milliseconds wait,
                                     std::string* error) {
  std::vector<Received> got;
  const ReadResult r = transport.receive(wait);
  if (r.status == ReadResult::Status::kError) *error = r.error;
  if (r.status != ReadResult::Status::kData) return got;
  for_each_chunk(r, [&](std::string_view chunk, bool packet_end) {
    for (auto& g : reader.feed(chunk, packet_end)) got.push_back(std::move(g));
  });
  return got;
}

}  // namespace auv::link
