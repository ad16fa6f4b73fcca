// Without DDS-Security an announcement is a claim anyone can copy: two live participants claiming
// one program of one vehicle, or a claim of a process the launcher did not start, is a conflict the
// vehicle side refuses to fly with. Real participants on a DDS domain of this test's own, announcing
// what the test makes them say.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "auv/common/dds.hpp"
#include "auv/common/health.hpp"
#include "auv/common/vehicle_side.hpp"

namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 229;  // reader_inbox_test 228, liveliness_test 230, node_lifetime_test 231

// ctest runs these tests as processes of their own, in parallel, on that one domain: each claims a
// vehicle of its own and keeps its endpoints in a partition of its own, so it hears only itself.
const std::uint32_t kVehicle = 1000 + static_cast<std::uint32_t>(getpid() % 1000000);
std::string vehicle_text() { return std::to_string(kVehicle); }

std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// A participant announcing itself as program of this test's vehicle with this pid on this host.
std::unique_ptr<auv::dds::Participant> claimant(const std::string& name, const std::string& program, long pid,
                                                std::uint32_t vehicle = kVehicle) {
  auv::dds::DdsOptions o;
  o.domain_id = kDomain;
  o.qos_file = auv::dds::default_qos_file();
  o.partition = "claim_test_" + std::to_string(getpid());
  o.user_data = "auv program=" + program + " vehicle=" + std::to_string(vehicle) + " host=" + this_host() +
                " pid=" + std::to_string(pid) + " started_ns=1 side=control";
  return std::make_unique<auv::dds::Participant>(o, name);
}

// The observer's view once it has discovered n peers of this test's vehicle (bounded wait).
bool discovered(const auv::dds::Participant& observer, std::size_t n) {
  for (const auto until = std::chrono::steady_clock::now() + 10s; std::chrono::steady_clock::now() < until;) {
    std::size_t ours = 0;
    for (const auto& [prefix, peer] : observer.peers()) {
      const auto a = auv::parse_announcement(peer.user_data);
      if (a && a->vehicle_id == kVehicle) ++ours;
    }
    if (ours >= n) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

// A pid that was this test's child and is gone now.
long dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

const std::vector<std::string> kPrograms = {"auv_guidance", "auv_mpc", "auv_recorder"};

}  // namespace

TEST(ClaimConflict, OneClaimEachIsNoConflict) {
  auto observer = claimant("claim_plant", "auv_plant", getpid());
  auto mpc = claimant("claim_mpc", "auv_mpc", getpid());
  auto guidance = claimant("claim_guidance", "auv_guidance", getpid());
  ASSERT_TRUE(discovered(*observer, 2));
  EXPECT_EQ(auv::claim_conflict(*observer, kVehicle, kPrograms, {}), "");
  EXPECT_EQ(auv::claim_conflict(*observer, kVehicle, kPrograms, {{"auv_mpc", getpid()}, {"auv_guidance", getpid()}}),
            "");
}

TEST(ClaimConflict, TwoLiveParticipantsClaimingOneProgramAreAConflict) {
  auto observer = claimant("claim_plant", "auv_plant", getpid());
  auto real = claimant("claim_mpc", "auv_mpc", getpid());
  auto copy = claimant("claim_copy", "auv_mpc", getpid());  // the real one's announcement, copied
  ASSERT_TRUE(discovered(*observer, 2));
  const std::string conflict = auv::claim_conflict(*observer, kVehicle, kPrograms, {});
  EXPECT_NE(conflict.find("auv_mpc of vehicle " + vehicle_text() + " is claimed by 2 live participants"),
            std::string::npos)
      << conflict;
  EXPECT_NE(conflict.find("claim_copy"), std::string::npos) << conflict;
  EXPECT_NE(conflict.find("claim_mpc"), std::string::npos) << conflict;
  // Another vehicle's processes are not this one's.
  EXPECT_EQ(auv::claim_conflict(*observer, kVehicle + 1, kPrograms, {}), "");
}

TEST(ClaimConflict, AClaimOfAProcessTheLauncherDidNotStartIsAConflict) {
  auto observer = claimant("claim_plant", "auv_plant", getpid());
  auto forged = claimant("claim_forged", "auv_mpc", 1);  // a live pid, not the launcher's
  ASSERT_TRUE(discovered(*observer, 1));
  const std::string conflict = auv::claim_conflict(*observer, kVehicle, kPrograms, {{"auv_mpc", getpid()}});
  EXPECT_NE(conflict.find("auv_mpc of vehicle " + vehicle_text() + " is claimed by participant \"claim_forged\""),
            std::string::npos)
      << conflict;
  EXPECT_NE(conflict.find("pid 1 on"), std::string::npos) << conflict;
  EXPECT_NE(conflict.find("not the auv_mpc the launcher started (pid " + std::to_string(getpid())), std::string::npos)
      << conflict;
}

// The plant's first look (before its writers exist) judges claims as its start gate does: with the
// launcher's pids, a claim of a process it did not start is refused there and then.
TEST(ClaimConflict, ARestartedPlantsFirstLookKnowsTheLaunchersPids) {
  auto observer = claimant("claim_plant", "auv_plant", getpid());
  auto forged = claimant("claim_forged", "auv_mpc", 1);  // a live pid, not the launcher's
  ASSERT_TRUE(discovered(*observer, 1));
  auv::Health health(*observer, "auv_plant", kVehicle, 0.5);
  EXPECT_FALSE(auv::restarted_plant_refuses(*observer, health, "auv_plant", kVehicle, 200ms));  // one claim each
  EXPECT_TRUE(
      auv::restarted_plant_refuses(*observer, health, "auv_plant", kVehicle, 200ms, false, {{"auv_mpc", getpid()}}));
}

TEST(ClaimConflict, AKilledProcessThatDiscoveryStillListsIsNoClaim) {
  auto observer = claimant("claim_plant", "auv_plant", getpid());
  auto killed = claimant("claim_killed", "auv_guidance", dead_pid());  // a guidance killed, restarted
  auto restarted = claimant("claim_restarted", "auv_guidance", getpid());
  ASSERT_TRUE(discovered(*observer, 2));
  EXPECT_EQ(auv::claim_conflict(*observer, kVehicle, kPrograms, {}), "");
  EXPECT_EQ(auv::claim_conflict(*observer, kVehicle, kPrograms, {{"auv_guidance", getpid()}}), "");
}

TEST(ClaimConflict, TheLaunchersListIsReadStrictly) {
  const auv::ExpectedPeers e = auv::parse_expected_peers("auv_recorder=12 auv_guidance=13  auv_mpc=14");
  EXPECT_EQ(e, (auv::ExpectedPeers{{"auv_recorder", 12}, {"auv_guidance", 13}, {"auv_mpc", 14}}));
  EXPECT_TRUE(auv::parse_expected_peers("").empty());
  for (const char* bad : {"auv_mpc", "auv_mpc=", "auv_mpc=x1", "=12", "auv_mpc=0", "auv_mpc=-3",
                          "auv_mpc=12 auv_mpc=13", "auv_mpc=12345678901"})
    EXPECT_THROW(auv::parse_expected_peers(bad), std::invalid_argument) << bad;
}

namespace {
// The program's samples as the plant's reader takes them: which writers' were admitted.
struct Admission {
  std::vector<std::uint64_t> admitted_seqs;
  std::uint64_t rejected = 0;
};

// Takes expected_samples samples (bounded wait) through mpc, the plant's rule for auv/rudder.
Admission take_rudder_commands(auv::AnnouncedWriters& mpc, auv::dds::Reader<auv::msg::RudderCommand>& reader,
                               std::size_t expected_samples) {
  Admission result;
  std::size_t taken = 0;
  for (const auto until = std::chrono::steady_clock::now() + 10s;
       taken < expected_samples && std::chrono::steady_clock::now() < until;) {
    while (auto s = reader.take_sample()) {
      ++taken;
      if (mpc.admits(s->writer)) result.admitted_seqs.push_back(s->msg.seq());
    }
    std::this_thread::sleep_for(10ms);
  }
  result.rejected = mpc.rejected();
  return result;
}

auv::msg::RudderCommand command(std::uint64_t seq) {
  auv::msg::RudderCommand u;
  u.vehicle_id(kVehicle);
  u.seq(seq);
  return u;
}
}  // namespace

TEST(ClaimConflict, OnlyTheFirstLiveClaimantsSamplesAreAdmittedAndACorpsesNever) {
  auto plant = claimant("claim_plant", "auv_plant", getpid());
  auto real = claimant("claim_mpc", "auv_mpc", getpid());
  auto copy = claimant("claim_copy", "auv_mpc", getpid());
  auto corpse = claimant("claim_corpse", "auv_mpc", dead_pid());
  ASSERT_TRUE(discovered(*plant, 3));
  auv::dds::Signal signal;
  auv::dds::Reader<auv::msg::RudderCommand> reader(*plant, signal);
  auv::dds::Writer<auv::msg::RudderCommand> real_writer(*real), copy_writer(*copy), corpse_writer(*corpse);
  for (auto* w : {&real_writer, &copy_writer, &corpse_writer}) ASSERT_TRUE(w->wait_for_readers(1, 10s));
  for (const auto until = std::chrono::steady_clock::now() + 10s;
       reader.matched() < 3 && std::chrono::steady_clock::now() < until;)
    std::this_thread::sleep_for(10ms);
  ASSERT_EQ(reader.matched(), 3);

  auv::AnnouncedWriters mpc(*plant, {"auv_mpc"}, kVehicle);
  ASSERT_TRUE(real_writer.write(command(1)));  // the real MPC answers first
  EXPECT_EQ(take_rudder_commands(mpc, reader, 1).admitted_seqs, std::vector<std::uint64_t>{1});
  ASSERT_TRUE(copy_writer.write(command(2)));
  ASSERT_TRUE(corpse_writer.write(command(3)));
  ASSERT_TRUE(real_writer.write(command(4)));
  const Admission a = take_rudder_commands(mpc, reader, 3);
  EXPECT_EQ(a.admitted_seqs, std::vector<std::uint64_t>{4});  // the copy's and the corpse's dropped
  EXPECT_EQ(a.rejected, 2u);
}

TEST(ClaimConflict, WithTheLaunchersListOnlyItsProcessIsAdmitted) {
  auto plant = claimant("claim_plant", "auv_plant", getpid());
  auto forged = claimant("claim_forged", "auv_mpc", 1);  // live, and not the launcher's
  ASSERT_TRUE(discovered(*plant, 1));
  auv::dds::Signal signal;
  auv::dds::Reader<auv::msg::RudderCommand> reader(*plant, signal);
  auv::dds::Writer<auv::msg::RudderCommand> forged_writer(*forged);
  ASSERT_TRUE(forged_writer.wait_for_readers(1, 10s));
  for (const auto until = std::chrono::steady_clock::now() + 10s;
       reader.matched() < 1 && std::chrono::steady_clock::now() < until;)
    std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(forged_writer.write(command(1)));
  ASSERT_TRUE(forged_writer.wait_for_acknowledgments(10s));
  auv::AnnouncedWriters mpc(*plant, {"auv_mpc"}, kVehicle, "", {{"auv_mpc", getpid()}});
  const Admission a = take_rudder_commands(mpc, reader, 1);
  EXPECT_TRUE(a.admitted_seqs.empty());
  EXPECT_EQ(a.rejected, 1u);
}
