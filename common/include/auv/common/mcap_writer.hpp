// A writer of MCAP files (https://mcap.dev/spec, major version 0): messages grouped in uncompressed
// chunks, each followed by its message indexes, then a summary (schemas, channels, chunk indexes,
// statistics), summary offsets and the footer, so that a reader seeks by time and topic. Plain
// C++17: bytes go to a std::ostream, nothing else is touched.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace auv::mcap {

// The 8 bytes that begin and end every MCAP file: 0x89 "MCAP" '0' (major version) "\r\n".
extern const char kMagic[8];

// The record opcodes of the specification.
enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32), continued from crc:
// crc32(b, nb, crc32(a, na)) is the CRC of a followed by b.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

struct WriterOptions {
  std::string profile;  // the Header's profile ("" : none of the well-known ones)
  std::string library;  // the Header's library: who wrote the file
  // A chunk is written out once its records reach this many bytes (or on flush_chunk()).
  std::size_t chunk_size = 256 * 1024;
};

// Writes one MCAP file to out, in order: the magic and the Header at construction, chunks as
// messages come, the rest at finish(). Schema and Channel records go into the chunk being filled
// (so a reader recovering a file without its summary still finds them before their messages) and
// are repeated in the summary. Offsets are counted by the writer, so out needs no seeking.
// Not thread-safe; out must outlive the writer.
class Writer {
 public:
  Writer(std::ostream& out, WriterOptions options);
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // A schema: its id (1, 2, ...). encoding: e.g. "omgidl"; data: the schema text.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  // A channel of that schema (0: none): its id (0, 1, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // One message on a channel: log_time when it was recorded, publish_time when it was sent [ns].
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Writes the chunk being filled, if it holds any record, with its message indexes.
  void flush_chunk();
  // The last chunk, DataEnd, the summary, the summary offsets, the Footer and the magic. Once.
  void finish();
  bool finished() const { return finished_; }
  // Bytes given to out so far.
  std::uint64_t bytes_written() const { return offset_; }
  std::uint64_t message_count() const { return message_count_; }

 private:
  struct ChannelInfo {
    std::uint16_t schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct SchemaInfo {
    std::string name, encoding, data;
  };
  void emit(const std::string& bytes, bool in_data_section);
  void check_open() const;
  std::string schema_record(std::uint16_t id) const;
  std::string channel_record(std::uint16_t id) const;

  std::ostream& out_;
  WriterOptions options_;
  bool finished_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;         // of every byte of the data section so far, from the leading magic
  std::vector<SchemaInfo> schemas_;    // id = index + 1
  std::vector<ChannelInfo> channels_;  // id = index
  // The chunk being filled.
  std::string chunk_records_;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // log_time, offset
  // For the summary.
  std::vector<std::string> chunk_index_records_;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ = 0, end_time_ = 0;
  std::uint32_t chunk_count_ = 0;
};

}  // namespace auv::mcap
