// What the configuration tests share: a file's text, a shipped mission's text with its relative
// references (vehicle, yaw model) made absolute so a copy loads from anywhere, and a temporary file
// that is removed with the object.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace auv::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A mission's text with its ../vehicles/ and ../models/ references made absolute.
inline std::string absolute_references(const std::string& text) {
  return std::regex_replace(text, std::regex("\\.\\./(vehicles|models)/"), std::string(AUV_SOURCE_DIR) + "/config/$1/");
}

// config/missions/<name>.yaml as text, as shipped.
inline std::string mission_text(const std::string& name) {
  return read_text(std::string(AUV_SOURCE_DIR) + "/config/missions/" + name + ".yaml");
}

// text with its first `from` replaced by `to` (a test setup error when `from` is not in it).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/auv_test_XXXXXX.yaml";
    const int fd = mkstemps(name, 5);
    EXPECT_GE(fd, 0);
    path_ = name;
    std::FILE* f = fdopen(fd, "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace auv::test
