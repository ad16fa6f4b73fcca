// Lifetimes of DDS callbacks: a handler a node registers on a reader must never run after the
// object that registered it (and everything its closure captures) is gone. Fast DDS calls listeners
// on its own threads, so a sample arriving during teardown is the case to test, with real
// participants on a DDS domain of this test's own.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "auv/common/dds.hpp"
#include "auv/common/node.hpp"

namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 231;  // no integration test uses it (they use 60..199)
constexpr int kRounds = 8;    // each a fresh participant: the old code crashed in the first rounds

auv::dds::DdsOptions options() {
  auv::dds::DdsOptions o;
  o.domain_id = kDomain;
  o.qos_file = auv::dds::default_qos_file();
  return o;
}

// What a node's step closure captures: here a heap object that counts calls and knows whether it
// has been destroyed.
struct Captured {
  explicit Captured(std::atomic<bool>* d) : destroyed(d) {}
  Captured(const Captured&) = delete;
  ~Captured() { destroyed->store(true); }
  std::atomic<bool>* destroyed;
  std::atomic<int> calls{0};
};

TEST(NodeLifetime, NoHandlerRunsAfterTheStepperIsGone) {
  auv::dds::Participant sender(options(), "lifetime_sender");
  auv::dds::Writer<auv::msg::VehicleState> writer(sender);
  std::atomic<bool> stop_writing{false};
  std::thread pump([&] {
    auv::msg::VehicleState s;
    std::uint64_t seq = 0;
    while (!stop_writing) {
      s.seq(seq++);
      writer.write(s);
      std::this_thread::sleep_for(50us);
    }
  });

  std::atomic<int> calls_after_destruction{0};
  int rounds_with_data = 0;
  for (int round = 0; round < kRounds; ++round) {
    std::atomic<bool> destroyed{false};
    auv::dds::Participant receiver(options(), "lifetime_receiver");
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::VehicleState> reader(receiver, signal);
    auto captured = std::make_unique<Captured>(&destroyed);
    Captured* c = captured.get();
    {
      auto stepper = std::make_unique<auv::ListenerStepper>(
          std::vector<auv::dds::ReaderBase*>{&reader}, [&destroyed, &calls_after_destruction, c] {
            if (destroyed.load()) {
              ++calls_after_destruction;
              return;
            }
            ++c->calls;
            std::this_thread::sleep_for(20us);  // widen the window in which teardown meets a call
          });
      const auto until = std::chrono::steady_clock::now() + 5s;
      while (c->calls < 20 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(1ms);
      if (c->calls >= 20) ++rounds_with_data;
      // Teardown as in a node: the stepper goes first, then what its closure captured; the reader,
      // still matched and receiving, outlives both.
      stepper.reset();
      captured.reset();
    }
    std::this_thread::sleep_for(20ms);  // samples keep arriving at the reader meanwhile
  }
  stop_writing = true;
  pump.join();
  EXPECT_EQ(rounds_with_data, kRounds) << "the reader did not receive samples: the test proves nothing";
  EXPECT_EQ(calls_after_destruction.load(), 0);
}

}  // namespace
