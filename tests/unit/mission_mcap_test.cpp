// mission.mcap's writer in the recorder: the IDL built in is idl/auv_msgs.idl, one schema per type,
// and the file is finished (summary, footer, magic) by finish() or, on an early end, by the
// destructor.
#include "mission_mcap.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using auv::recorder::MissionRecording;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "mission_mcap_test_" + std::to_string(::getpid()) + "_" + name + ".mcap";
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

const std::string kMagic("\x89MCAP0\r\n", 8);

}  // namespace

TEST(MissionMcap, TheBuiltInIdlIsTheRepositorysIdl) {
  EXPECT_EQ(std::string(auv::recorder::topic_types_idl()),
            read_file(std::string(AUV_SOURCE_DIR) + "/idl/auv_msgs.idl"));
}

TEST(MissionMcap, OneSchemaPerTypeHoweverManyTopics) {
  const std::string path = temp_path("schemas");
  {
    MissionRecording r(path, 1 << 20);
    const auto a = r.add_topic("auv/state", "auv::msg::VehicleState");
    const auto b = r.add_topic("auv/state_copy", "auv::msg::VehicleState");
    const auto c = r.add_topic("auv/rudder", "auv::msg::RudderCommand");
    EXPECT_NE(a, b);
    EXPECT_NE(b, c);
    r.finish();
  }
  const std::string file = read_file(path);
  // Each schema's text once in the first chunk and once in the summary.
  const std::string idl = auv::recorder::topic_types_idl();
  EXPECT_EQ(count(file, idl), 4u);
  EXPECT_EQ(count(file, "auv::msg::VehicleState" + std::string("\x06\0\0\0omgidl", 10)), 2u);
  std::remove(path.c_str());
}

TEST(MissionMcap, TheDestructorFinishesAFileLeftOpen) {
  const std::string path = temp_path("early_end");
  {
    MissionRecording r(path, 1 << 20);
    const auto s = r.add_topic("auv/state", "auv::msg::VehicleState");
    r.write(s, 1, 2000, 1000, {0, 1, 0, 0, 42});
    r.flush();
    // A flushed chunk is on the disk at once; the summary is not yet.
    const std::string so_far = read_file(path);
    EXPECT_EQ(so_far.substr(0, 8), kMagic);
    EXPECT_NE(so_far.substr(so_far.size() - 8), kMagic);
    EXPECT_EQ(r.messages(), 1u);
  }  // an early end: no finish() called
  const std::string file = read_file(path);
  EXPECT_EQ(file.substr(file.size() - 8), kMagic);
  std::remove(path.c_str());
}

TEST(MissionMcap, AFinishedRecordingTakesNoMore) {
  const std::string path = temp_path("finished");
  MissionRecording r(path, 1 << 20);
  const auto s = r.add_topic("auv/state", "auv::msg::VehicleState");
  r.finish();
  const std::string file = read_file(path);
  EXPECT_THROW(r.write(s, 1, 1, 1, {0, 1, 0, 0}), std::logic_error);
  r.finish();  // again: nothing
  r.flush();
  EXPECT_EQ(read_file(path), file);
  std::remove(path.c_str());
}

TEST(MissionMcap, AFileThatCannotBeCreatedIsAStorageError) {
  EXPECT_THROW(MissionRecording("/nonexistent-dir/mission.mcap"), auv::StorageError);
}
