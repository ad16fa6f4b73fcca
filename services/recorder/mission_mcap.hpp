// mission.mcap: every sample the recorder takes, as it came, in an MCAP file (auv/common/mcap_writer):
// one channel per topic (message encoding cdr, the CDR bytes of the wire), one schema per type (the
// text of idl/auv_msgs.idl, built into the program, schema encoding omgidl). No DDS: the node hands
// in serialized payloads and times.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "auv/common/mcap_writer.hpp"
#include "auv/common/runtime.hpp"

namespace auv::recorder {

// The OMG IDL of every topic type (idl/auv_msgs.idl as it was built).
const char* topic_types_idl();

// Chunks are written out at this size, or by flush() (the recorder's once a second), whichever is
// first: a recorder killed loses at most the chunk in hand.
constexpr std::size_t kMcapChunkBytes = 256 * 1024;

class MissionRecording {
 public:
  // Creates path (truncates it); throws StorageError when it cannot.
  explicit MissionRecording(const std::string& path, std::size_t chunk_bytes = kMcapChunkBytes);
  // Finishes the file (summary and footer) if finish() was not called, unless a write failed.
  ~MissionRecording();
  MissionRecording(const MissionRecording&) = delete;
  MissionRecording& operator=(const MissionRecording&) = delete;

  // A channel for a topic of that type (the fully-qualified IDL name, auv::msg::VehicleState): its
  // id. One schema per type, however many topics carry it.
  std::uint16_t add_topic(const std::string& topic, const std::string& type_name);
  // One sample: received at log_time_ns, written at publish_time_ns (0: unknown, the log time is
  // used), sequence: the writer's. Throws StorageError when the file cannot be written.
  void write(std::uint16_t channel, std::uint64_t sequence, std::int64_t log_time_ns, std::int64_t publish_time_ns,
             const std::vector<std::uint8_t>& payload);
  // Puts the chunk in hand on the disk.
  void flush();
  // The summary, the footer: a complete, indexed file. After this, writes are refused.
  void finish();
  std::uint64_t messages() const { return writer_.message_count(); }
  const std::string& path() const { return file_.path(); }

 private:
  // Moves what the writer produced into the file as one record: whole or not at all.
  void drain();
  RecordFile file_;
  std::ostringstream pending_;
  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> schemas_;
  bool failed_ = false;
};

}  // namespace auv::recorder
