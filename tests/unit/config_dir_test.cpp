// Where the programs find config/ (common/src/config_dir.cpp): the site override, then the install
// prefix beside the program, then the build tree; and the places that ask it (link files here).
#include "auv/common/config_dir.hpp"

#include <gtest/gtest.h>

#include <stdlib.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "auv/common/config_reader.hpp"
#include "link_config.hpp"

namespace {

using auv::ConfigDirError;
using auv::find_config_dir;

// A file system of the named folders only.
auto folders(std::set<std::string> dirs) {
  return [dirs](const std::string& p) { return dirs.count(p) > 0; };
}

const std::string kExe = "/opt/auv/bin/auv_sim";
const std::string kInstalled = "/opt/auv/bin/../share/auv/config";
const std::string kBuildTree = "/opt/auv/bin/../../share/auv/config";

std::string canonical(const std::string& p) { return std::filesystem::canonical(p).string(); }

// Sets (or unsets, for nullptr) AUV_CONFIG_DIR for one scope.
class ScopedConfigDir {
 public:
  explicit ScopedConfigDir(const char* value) {
    if (const char* old = std::getenv("AUV_CONFIG_DIR")) old_ = old;
    if (value) setenv("AUV_CONFIG_DIR", value, 1);
    else unsetenv("AUV_CONFIG_DIR");
  }
  ~ScopedConfigDir() {
    if (old_.empty()) unsetenv("AUV_CONFIG_DIR");
    else setenv("AUV_CONFIG_DIR", old_.c_str(), 1);
  }

 private:
  std::string old_;
};

TEST(ConfigDirTest, InstallPrefixBeforeBuildTree) {
  EXPECT_EQ(find_config_dir(nullptr, kExe, folders({kInstalled, kBuildTree})), kInstalled);
}

TEST(ConfigDirTest, BuildTreeWhenNothingIsInstalledBesideTheProgram) {
  EXPECT_EQ(find_config_dir(nullptr, kExe, folders({kBuildTree})), kBuildTree);
}

TEST(ConfigDirTest, SiteOverrideWinsOverBoth) {
  EXPECT_EQ(find_config_dir("/etc/auv/config", kExe, folders({"/etc/auv/config", kInstalled, kBuildTree})),
            "/etc/auv/config");
}

TEST(ConfigDirTest, MissingSiteOverrideIsAnErrorNotAFallBack) {
  try {
    find_config_dir("/etc/auv/missing", kExe, folders({kInstalled, kBuildTree}));
    FAIL() << "a missing AUV_CONFIG_DIR fell back to the shipped files";
  } catch (const ConfigDirError& e) {
    EXPECT_NE(std::string(e.what()).find("AUV_CONFIG_DIR=/etc/auv/missing"), std::string::npos) << e.what();
  }
}

TEST(ConfigDirTest, EmptyOverrideIsNoOverride) {
  EXPECT_EQ(find_config_dir("", kExe, folders({kInstalled})), kInstalled);
}

TEST(ConfigDirTest, NoFolderNamesEveryPlaceLookedIn) {
  try {
    find_config_dir(nullptr, kExe, folders({}));
    FAIL() << "no folder, no error";
  } catch (const ConfigDirError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(kInstalled), std::string::npos) << m;
    EXPECT_NE(m.find(kBuildTree), std::string::npos) << m;
    EXPECT_NE(m.find("AUV_CONFIG_DIR"), std::string::npos) << m;
  }
}

// This test program lives in the build tree (build/tests/unit/): it finds the source's config/
// through build/share/auv/config, resolved to the real folder.
TEST(ConfigDirTest, ThisBuildTreeFindsTheSourceConfig) {
  ScopedConfigDir none(nullptr);
  EXPECT_EQ(auv::config_dir(), canonical(std::string(AUV_SOURCE_DIR) + "/config"));
  EXPECT_EQ(auv::link::resolve_link_path("udp"),
            canonical(std::string(AUV_SOURCE_DIR) + "/config") + "/bridge/udp.yaml");
}

TEST(ConfigDirTest, SiteConfigServesNamedLinkFiles) {
  char tmpl[] = "/tmp/auv_config_dir_test.XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string site = tmpl;
  std::filesystem::create_directories(site + "/bridge");
  std::ofstream(site + "/bridge/site_link.yaml") << "link: {}\n";
  {
    ScopedConfigDir env(site.c_str());
    EXPECT_EQ(auv::config_dir(), canonical(site));
    EXPECT_EQ(auv::link::resolve_link_path("site_link"), canonical(site) + "/bridge/site_link.yaml");
    // The shipped udp.yaml is not there: the site config is the only place looked in.
    EXPECT_THROW(auv::link::resolve_link_path("udp"), auv::ConfigError);
  }
  std::filesystem::remove_all(site);
}

}  // namespace
