// DDS-Security: a peer's certificate subject is tied to its GUID prefix (dds.cpp). The prefixes are
// those Fast DDS 2.9.1 gave participants whose certificates (scripts/make_security.sh) have these
// subjects: its first 6 bytes depend on the subject only.
#include <gtest/gtest.h>

#include "auv/common/dds.hpp"

namespace {
eprosima::fastrtps::rtps::GuidPrefix_t prefix(const char* hex) {
  eprosima::fastrtps::rtps::GuidPrefix_t p;
  for (std::size_t i = 0; i < p.size; ++i)
    p.value[i] = static_cast<unsigned char>(std::stoul(std::string(hex + 2 * i, 2), nullptr, 16));
  return p;
}
const char* kRecorder = "/O=AUV pipeline tracker/CN=auv_recorder";
const char* kGuidance = "/O=AUV pipeline tracker/CN=auv_guidance";
}  // namespace

TEST(PeerIdentity, TheSubjectAParticipantsGuidWasMadeFromIsProven) {
  EXPECT_TRUE(auv::dds::subject_gives_prefix(kRecorder, prefix("8a7d50d4b65b7386423a1bb3")));
  EXPECT_TRUE(auv::dds::subject_gives_prefix(kRecorder, prefix("8a7d50d4b65b3195021e9161")));
  EXPECT_TRUE(auv::dds::subject_gives_prefix(kGuidance, prefix("b296b9ee3c8fecabdf764235")));
}

TEST(PeerIdentity, AnotherSubjectIsNot) {
  EXPECT_FALSE(auv::dds::subject_gives_prefix(kGuidance, prefix("8a7d50d4b65b7386423a1bb3")));
  EXPECT_FALSE(
      auv::dds::subject_gives_prefix("/O=AUV pipeline tracker/CN=auv_plant", prefix("8a7d50d4b65b7386423a1bb3")));
  // the same subject's bits without the leading 1 bit of a secure participant
  EXPECT_FALSE(auv::dds::subject_gives_prefix(kRecorder, prefix("0a7d50d4b65b7386423a1bb3")));
}

TEST(PeerIdentity, ASubjectThatIsNotOneLineIsNotProven) {
  EXPECT_FALSE(auv::dds::subject_gives_prefix("", prefix("8a7d50d4b65b7386423a1bb3")));
  EXPECT_FALSE(
      auv::dds::subject_gives_prefix("CN=auv_recorder,O=AUV pipeline tracker", prefix("8a7d50d4b65b7386423a1bb3")));
  EXPECT_FALSE(
      auv::dds::subject_gives_prefix("/O=AUV pipeline tracker/auv_recorder", prefix("8a7d50d4b65b7386423a1bb3")));
}

TEST(PeerIdentity, TheCommonNameIsTheLastCn) {
  EXPECT_EQ(auv::dds::common_name(kRecorder), "auv_recorder");
  EXPECT_EQ(auv::dds::common_name("/CN=auv_plant/O=AUV pipeline tracker"), "auv_plant");
  EXPECT_EQ(auv::dds::common_name("/O=AUV pipeline tracker"), "");
  EXPECT_EQ(auv::dds::vehicle_of_subject("/O=AUV pipeline tracker/OU=vehicle_12/CN=auv_plant"), "12");
  EXPECT_EQ(auv::dds::vehicle_of_subject("/O=AUV pipeline tracker/OU=vehicle_3"), "3");
  EXPECT_EQ(auv::dds::vehicle_of_subject(kRecorder), "");
}
