#include "mission_mcap.hpp"

#include <algorithm>
#include <stdexcept>

#include "auv/common/cli.hpp"

namespace auv::recorder {

namespace {
#include "auv_msgs_idl.inc"  // kTopicTypesIdl: idl/auv_msgs.idl (services/recorder/CMakeLists.txt)
}  // namespace

const char* topic_types_idl() { return kTopicTypesIdl; }

MissionRecording::MissionRecording(const std::string& path, std::size_t chunk_bytes)
    : file_(path), writer_(pending_, {"", version_line("auv_recorder"), chunk_bytes}) {
  drain();
}

MissionRecording::~MissionRecording() {
  if (failed_ || writer_.finished()) return;
  try {
    finish();
  } catch (const std::exception&) {
    // The error of a destructor has nobody to go to; the file then ends with its last whole chunk.
  }
}

std::uint16_t MissionRecording::add_topic(const std::string& topic, const std::string& type_name) {
  auto it = schemas_.find(type_name);
  if (it == schemas_.end())
    it = schemas_.emplace(type_name, writer_.add_schema(type_name, "omgidl", kTopicTypesIdl)).first;
  return writer_.add_channel(it->second, topic, "cdr");
}

void MissionRecording::write(std::uint16_t channel, std::uint64_t sequence, std::int64_t log_time_ns,
                             std::int64_t publish_time_ns, const std::vector<std::uint8_t>& payload) {
  if (failed_) return;  // said once already, when it failed
  const auto log_time = static_cast<std::uint64_t>(std::max<std::int64_t>(log_time_ns, 0));
  const std::uint64_t publish_time = publish_time_ns > 0 ? static_cast<std::uint64_t>(publish_time_ns) : log_time;
  // MCAP's sequence is 32 bits: a writer's DDS sequence number modulo 2^32.
  writer_.write_message(channel, static_cast<std::uint32_t>(sequence), log_time, publish_time, payload.data(),
                        payload.size());
  drain();
}

void MissionRecording::flush() {
  if (failed_ || writer_.finished()) return;
  writer_.flush_chunk();
  drain();
}

void MissionRecording::finish() {
  if (failed_ || writer_.finished()) return;
  writer_.finish();
  drain();
}

void MissionRecording::drain() {
  if (pending_.tellp() <= 0) return;
  const std::string bytes = pending_.str();
  pending_.str("");
  try {
    file_.append(bytes);
  } catch (const StorageError&) {
    // The writer counted these bytes as written: nothing more can go after them. The file ends with
    // its last whole chunk (RecordFile cut the torn one off), which a reader recovers.
    failed_ = true;
    throw;
  }
}

}  // namespace auv::recorder
